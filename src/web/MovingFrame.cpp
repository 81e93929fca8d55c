// SPDX-License-Identifier: MIT
#include "web/MovingFrame.h"

#include <algorithm>
#include <cmath>

#include "gl/Api.h"

namespace shadelab::web {

void MovingFrame::render(render::Renderer& renderer, const scene::Scene& scene,
                         render::DefaultFramebufferTarget& window, double timeSeconds,
                         double scale) {
    const auto side = [scale](int full) {
        return std::clamp(static_cast<int>(std::lround(full * scale)), 1, full);
    };
    const int w = side(window.width()), h = side(window.height());
    if (!offscreen_ || offscreen_->width() != w || offscreen_->height() != h) {
        offscreen_ = std::make_unique<render::FramebufferTarget>(w, h);
    }
    // Level of detail on for this frame only: the user's choice holds at rest.
    const render::RendererOptions chosen = renderer.options();
    render::RendererOptions cheap = chosen;
    cheap.levelOfDetail = true;
    renderer.setOptions(cheap);
    renderer.render(scene, *offscreen_, timeSeconds);
    renderer.setOptions(chosen);

    offscreen_->bind();
    GLint source = 0;
    glGetIntegerv(GL_FRAMEBUFFER_BINDING, &source);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(source));
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glDisable(GL_SCISSOR_TEST); // a blit is clipped by the scissor box
    glBlitFramebuffer(0, 0, w, h, 0, 0, window.width(), window.height(), GL_COLOR_BUFFER_BIT,
                      GL_LINEAR);
    window.bind();
}

} // namespace shadelab::web
