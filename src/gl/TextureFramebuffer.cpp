// SPDX-License-Identifier: MIT
#include "gl/TextureFramebuffer.h"

#include <stdexcept>
#include <string>

namespace shadelab::gl {

static GLuint newFramebuffer() {
    GLuint id = 0;
    glGenFramebuffers(1, &id);
    if (id == 0) {
        throw std::runtime_error("glGenFramebuffers failed");
    }
    return id;
}

TextureFramebuffer::TextureFramebuffer() : framebuffer_(newFramebuffer()) {}

void TextureFramebuffer::attach(const Texture& texture, GLenum face, int level, int size) {
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, face, texture.id(), level);
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        // WebGL2 draws into half floats only with EXT_color_buffer_float (docs/web.md).
        throw std::runtime_error("cannot draw into a half-float texture (framebuffer status " +
                                 std::to_string(status) + "); the GL lacks float render targets");
    }
    glViewport(0, 0, size, size);
}

} // namespace shadelab::gl
