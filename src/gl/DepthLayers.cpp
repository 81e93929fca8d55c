// SPDX-License-Identifier: MIT
#include "gl/DepthLayers.h"

#include <stdexcept>
#include <string>

namespace shadelab::gl {
namespace {

GLuint newTexture() {
    GLuint id = 0;
    glGenTextures(1, &id);
    return id;
}

GLuint newFramebuffer() {
    GLuint id = 0;
    glGenFramebuffers(1, &id);
    return id;
}

} // namespace

DepthLayers::DepthLayers(int size, int layers, bool linear)
    : texture_(newTexture()), framebuffer_(newFramebuffer()), size_(size), layers_(layers),
      linear_(!linear) {
    glBindTexture(GL_TEXTURE_2D_ARRAY, texture_.id());
    glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_DEPTH_COMPONENT24, size, size, layers, 0,
                 GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, nullptr);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAX_LEVEL, 0);
    setLinear(linear);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
    glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, texture_.id(), 0, 0);
    // glDrawBuffers, not glDrawBuffer: OpenGL ES and WebGL2 have only the former.
    const GLenum none = GL_NONE;
    glDrawBuffers(1, &none);
    glReadBuffer(GL_NONE);
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        throw std::runtime_error("shadow map framebuffer incomplete (status " +
                                 std::to_string(status) + ") at " + std::to_string(size) + "x" +
                                 std::to_string(size) + "x" + std::to_string(layers));
    }
}

void DepthLayers::setLinear(bool linear) {
    if (linear == linear_) {
        return;
    }
    linear_ = linear;
    glBindTexture(GL_TEXTURE_2D_ARRAY, texture_.id());
    const GLint filter = linear ? GL_LINEAR : GL_NEAREST;
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, filter);
}

void DepthLayers::bindLayer(int layer) const {
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
    glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, texture_.id(), 0, layer);
    glViewport(0, 0, size_, size_);
}

void DepthLayers::bindTexture(GLuint unit) const {
    glActiveTexture(GL_TEXTURE0 + unit);
    glBindTexture(GL_TEXTURE_2D_ARRAY, texture_.id());
    glActiveTexture(GL_TEXTURE0);
}

} // namespace shadelab::gl
