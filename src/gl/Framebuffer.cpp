// SPDX-License-Identifier: MIT
#include "gl/Framebuffer.h"

#include <algorithm>
#include <cstddef>
#include <stdexcept>
#include <string>

#include "gl/Limits.h"

namespace shadelab::gl {

void detail::deleteFramebuffer(GLuint id) {
    glDeleteFramebuffers(1, &id);
}
void detail::deleteRenderbuffer(GLuint id) {
    glDeleteRenderbuffers(1, &id);
}

static GLuint genFramebuffer() {
    GLuint id = 0;
    glGenFramebuffers(1, &id);
    return id;
}

static GLuint makeRenderbuffer(GLenum format, int width, int height, int samples) {
    GLuint id = 0;
    glGenRenderbuffers(1, &id);
    glBindRenderbuffer(GL_RENDERBUFFER, id);
    if (samples > 1) {
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, width, height);
    } else {
        glRenderbufferStorage(GL_RENDERBUFFER, format, width, height);
    }
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    return id;
}

static void checkComplete(int width, int height) {
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        throw std::runtime_error("the " + std::to_string(width) + "x" + std::to_string(height) +
                                 " framebuffer is incomplete (status 0x" + std::to_string(status) +
                                 "); try a smaller --size");
    }
}

static void checkSamples(int samples) {
    GLint maxSamples = 1;
    glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
    if (samples < 1 || samples > maxSamples) {
        throw std::invalid_argument("--samples " + std::to_string(samples) +
                                    " is outside what this GL driver renders (1 to " +
                                    std::to_string(maxSamples) + ")");
    }
}

Framebuffer::Framebuffer(int width, int height, int samples, bool stencil)
    : framebuffer_(genFramebuffer()), width_(width), height_(height), samples_(samples) {
    checkImageSize(width, height);
    checkSamples(samples);
    color_ = Handle<detail::deleteRenderbuffer>(makeRenderbuffer(GL_RGBA8, width, height, samples));
    // 24-bit depth, with a stencil beside it where asked (the viewer's outline).
    depth_ = Handle<detail::deleteRenderbuffer>(makeRenderbuffer(
        stencil ? GL_DEPTH24_STENCIL8 : GL_DEPTH_COMPONENT24, width, height, samples));
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_.id());
    glFramebufferRenderbuffer(GL_FRAMEBUFFER,
                              stencil ? GL_DEPTH_STENCIL_ATTACHMENT : GL_DEPTH_ATTACHMENT,
                              GL_RENDERBUFFER, depth_.id());
    checkComplete(width, height);
    if (samples > 1) {
        resolveFramebuffer_ = Handle<detail::deleteFramebuffer>(genFramebuffer());
        resolveColor_ =
            Handle<detail::deleteRenderbuffer>(makeRenderbuffer(GL_RGBA8, width, height, 1));
        glBindFramebuffer(GL_FRAMEBUFFER, resolveFramebuffer_.id());
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                                  resolveColor_.id());
        checkComplete(width, height);
    }
}

static void blit(GLuint from, GLuint to, int width, int height) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, from);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, to);
    glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
}

std::vector<std::uint8_t> Framebuffer::readRgba() const {
    if (samples_ == 1) {
        return readRgbaTopDown(framebuffer_.id(), width_, height_);
    }
    // A multisampled buffer cannot be read directly; the blit averages its samples.
    blit(framebuffer_.id(), resolveFramebuffer_.id(), width_, height_);
    return readRgbaTopDown(resolveFramebuffer_.id(), width_, height_);
}

void Framebuffer::blitTo(GLuint target) const {
    // Resolved into our own RGBA8 buffer first: a multisampled source may be blitted only into
    // a buffer of exactly its format, which a window's need not be.
    GLuint source = framebuffer_.id();
    if (samples_ > 1) {
        blit(source, resolveFramebuffer_.id(), width_, height_);
        source = resolveFramebuffer_.id();
    }
    blit(source, target, width_, height_);
    glBindFramebuffer(GL_FRAMEBUFFER, target);
    glViewport(0, 0, width_, height_);
}

void Framebuffer::blitScaledTo(GLuint target, int width, int height) const {
    GLuint source = framebuffer_.id();
    if (samples_ > 1) {
        blit(source, resolveFramebuffer_.id(), width_, height_);
        source = resolveFramebuffer_.id();
    }
    glBindFramebuffer(GL_READ_FRAMEBUFFER, source);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target);
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_LINEAR);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, target);
    glViewport(0, 0, width, height);
}

void Framebuffer::bind() const {
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
    glViewport(0, 0, width_, height_);
}

std::vector<std::uint8_t> readRgbaTopDown(GLuint framebuffer, int width, int height) {
    const auto rowBytes = static_cast<std::size_t>(width) * 4;
    // One buffer, flipped in place: on this project's machines the page faults of touching a
    // second fresh 4 MB buffer cost more than the read itself (docs/performance.md).
    std::vector<std::uint8_t> pixels(rowBytes * static_cast<std::size_t>(height));
    glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer);
    if (framebuffer == 0) {
        glReadBuffer(GL_BACK); // the frame just drawn, before the swap
    }
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    // GL's row 0 is the bottom one; an Image's is the top.
    for (int y = 0; y < height / 2; ++y) {
        const auto top = pixels.begin() + static_cast<std::ptrdiff_t>(y * rowBytes);
        const auto bottom =
            pixels.begin() + static_cast<std::ptrdiff_t>((height - 1 - y) * rowBytes);
        std::swap_ranges(top, top + static_cast<std::ptrdiff_t>(rowBytes), bottom);
    }
    return pixels;
}

} // namespace shadelab::gl
