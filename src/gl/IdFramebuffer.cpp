// SPDX-License-Identifier: MIT
#include "gl/IdFramebuffer.h"

#include <stdexcept>
#include <string>

#include "gl/Limits.h"

namespace shadelab::gl {
namespace {

GLuint genFramebuffer() {
    GLuint id = 0;
    glGenFramebuffers(1, &id);
    return id;
}

GLuint makeRenderbuffer(GLenum format, int width, int height) {
    GLuint id = 0;
    glGenRenderbuffers(1, &id);
    glBindRenderbuffer(GL_RENDERBUFFER, id);
    glRenderbufferStorage(GL_RENDERBUFFER, format, width, height);
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    return id;
}

} // namespace

IdFramebuffer::IdFramebuffer(int width, int height)
    : framebuffer_(genFramebuffer()), width_(width), height_(height) {
    checkImageSize(width, height);
    ids_ = Handle<detail::deleteRenderbuffer>(makeRenderbuffer(GL_R32UI, width, height));
    // Float depth: the world point read back from it stays well inside 0.01 of the surface.
    depth_ =
        Handle<detail::deleteRenderbuffer>(makeRenderbuffer(GL_DEPTH_COMPONENT32F, width, height));
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, ids_.id());
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_.id());
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        throw std::runtime_error("the " + std::to_string(width) + "x" + std::to_string(height) +
                                 " picking framebuffer is incomplete (status 0x" +
                                 std::to_string(status) + "); try a smaller --size");
    }
}

void IdFramebuffer::bind() const {
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
    glViewport(0, 0, width_, height_);
}

void IdFramebuffer::clear() const {
    // An integer attachment is cleared with the integer call; glClear's colour is a float.
    const GLuint none[4] = {0, 0, 0, 0};
    glClearBufferuiv(GL_COLOR, 0, none);
    const GLfloat far = 1.0f;
    glClearBufferfv(GL_DEPTH, 0, &far);
}

std::uint32_t IdFramebuffer::idAt(int x, int yFromBottom) const {
    // RGBA_INTEGER: the one integer format every GL and WebGL2 reads back; id is its red.
    GLuint id[4] = {0, 0, 0, 0};
    glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_.id());
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(x, yFromBottom, 1, 1, GL_RGBA_INTEGER, GL_UNSIGNED_INT, id);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    return id[0];
}

float IdFramebuffer::depthAt(int x, int yFromBottom) const {
    GLfloat depth = 1.0f;
    glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_.id());
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(x, yFromBottom, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &depth);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    return depth;
}

} // namespace shadelab::gl
