// SPDX-License-Identifier: MIT
#include "render/RenderTarget.h"

namespace shadelab::render {

io::Image FramebufferTarget::readBack() const {
    return io::Image(framebuffer_.width(), framebuffer_.height(), framebuffer_.readRgba());
}

void DefaultFramebufferTarget::bind() {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, width_, height_);
}

io::Image DefaultFramebufferTarget::readBack() const {
    return io::Image(width_, height_, gl::readRgbaTopDown(0, width_, height_));
}

} // namespace shadelab::render
