// SPDX-License-Identifier: MIT
#pragma once
// The page's cheap frames while something moves (docs/web.md, Frames that keep up): the scene
// drawn at a share of the canvas's size, with level of detail, into a framebuffer of its own,
// then stretched over the canvas. At rest the page draws the full picture straight into the
// canvas instead, so a resting page shows what `shadelab render` draws.

#include <memory>

#include "render/RenderTarget.h"
#include "render/Renderer.h"
#include "scene/Scene.h"

namespace shadelab::web {

class MovingFrame {
public:
    // `scale`, in (0, 1): the share of each side of `window` drawn.
    void render(render::Renderer& renderer, const scene::Scene& scene,
                render::DefaultFramebufferTarget& window, double timeSeconds, double scale);
    int width() const { return offscreen_ ? offscreen_->width() : 0; }
    int height() const { return offscreen_ ? offscreen_->height() : 0; }

private:
    std::unique_ptr<render::FramebufferTarget> offscreen_;
};

} // namespace shadelab::web
