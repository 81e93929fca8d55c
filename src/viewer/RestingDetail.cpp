// SPDX-License-Identifier: MIT
#include "viewer/RestingDetail.h"

#include <variant>

#include <imgui.h>

namespace shadelab::viewer {

void RestingDetail::noteCommand(const ViewerCommand& command) {
    // The camera's own commands (Look, Pan, Zoom, HoldMove) show as a changed view.
    if (std::holds_alternative<DragLight>(command) || std::holds_alternative<DragGizmo>(command)) {
        noteEdit();
    }
}

void RestingDetail::notePanel() {
    if (ImGui::GetCurrentContext() != nullptr && ImGui::IsAnyItemActive()) {
        noteEdit();
    }
}

void RestingDetail::render(render::Renderer& renderer, const scene::Scene& scene,
                           render::DefaultFramebufferTarget& window, double timeSeconds) {
    const scene::CameraState& camera = scene.camera.state();
    // The first frame always rests: what the window does while it opens (its first resize)
    // is no motion.
    moving_ = lastView_ &&
              (edited_ || *lastView_ != camera.view || *lastProjection_ != camera.projection);
    edited_ = false;
    drewOffscreen_ = !moving_ && restingSamples_ > 1;
    render::RenderTarget* target = &window;
    if (drewOffscreen_) {
        if (!offscreen_ || offscreen_->width() != window.width() ||
            offscreen_->height() != window.height()) {
            offscreen_.reset(); // the old buffers go before the new ones are allocated
            offscreen_ = std::make_unique<render::FramebufferTarget>(
                window.width(), window.height(), restingSamples_);
        }
        target = offscreen_.get();
    }
    // The options are the caller's (a test may turn LOD off altogether); only this frame's
    // copy changes.
    const render::RendererOptions chosen = renderer.options();
    render::RendererOptions thisFrame = chosen;
    thisFrame.levelOfDetail = chosen.levelOfDetail && moving_;
    renderer.setOptions(thisFrame);
    try {
        renderer.render(scene, *target, timeSeconds);
    } catch (...) {
        renderer.setOptions(chosen);
        throw;
    }
    renderer.setOptions(chosen);
    // Taken after the render, which sets the projection's aspect ratio from the target.
    lastView_ = scene.camera.state().view;
    lastProjection_ = scene.camera.state().projection;
}

void RestingDetail::present(render::DefaultFramebufferTarget& window) {
    if (drewOffscreen_) {
        offscreen_->copyToWindow();
    } else {
        window.bind();
    }
}

} // namespace shadelab::viewer
