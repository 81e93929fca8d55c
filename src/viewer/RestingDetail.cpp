// SPDX-License-Identifier: MIT
#include "viewer/RestingDetail.h"

#include <algorithm>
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

void RestingDetail::noteFrameSeconds(double seconds) {
    if (moving_ && budgetMilliseconds_ > 0.0) {
        stepMilliseconds_[static_cast<std::size_t>(drawnStep_)] = 1000.0 * seconds;
    }
}

int RestingDetail::chooseStep() {
    if (budgetMilliseconds_ <= 0.0) {
        return 0;
    }
    // Once a second at 30 fps, the step above the one in use is measured again.
    if (drawnStep_ > 0 && ++framesAtStep_ >= 30) {
        framesAtStep_ = 0;
        stepMilliseconds_[static_cast<std::size_t>(drawnStep_ - 1)] = 0.0;
    }
    for (int step = 0; step < steps - 1; ++step) {
        if (stepMilliseconds_[static_cast<std::size_t>(step)] <= budgetMilliseconds_) {
            return step;
        }
    }
    return steps - 1;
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
    const int step = moving_ ? chooseStep() : 0;
    if (moving_) {
        drawnStep_ = step;
    }
    drewReduced_ = step >= 2;
    render::RenderTarget* target = &window;
    if (drewReduced_) {
        const int width = std::max(1, window.width() / 2),
                  height = std::max(1, window.height() / 2);
        if (!reduced_ || reduced_->width() != width || reduced_->height() != height) {
            reduced_.reset();
            // A stencil for the selection's outline (render/OverlayPass.h), as the window has.
            reduced_ = std::make_unique<render::FramebufferTarget>(width, height, 1, true);
        }
        target = reduced_.get();
    } else if (drewOffscreen_) {
        if (!offscreen_ || offscreen_->width() != window.width() ||
            offscreen_->height() != window.height()) {
            offscreen_.reset(); // the old buffers go before the new ones are allocated
            offscreen_ = std::make_unique<render::FramebufferTarget>(
                window.width(), window.height(), restingSamples_, true);
        }
        target = offscreen_.get();
    }
    // The options are the caller's (a test may turn LOD off altogether); only this frame's
    // copy changes.
    const render::RendererOptions chosen = renderer.options();
    render::RendererOptions thisFrame = chosen;
    thisFrame.levelOfDetail = chosen.levelOfDetail && moving_;
    thisFrame.exactEnvironmentLobes = chosen.exactEnvironmentLobes && !moving_;
    renderer.setOptions(thisFrame);
    renderer.shadowPass().setOneTapFilter(step >= 1);
    try {
        renderer.render(scene, *target, timeSeconds);
    } catch (...) {
        renderer.setOptions(chosen);
        renderer.shadowPass().setOneTapFilter(false);
        throw;
    }
    renderer.setOptions(chosen);
    renderer.shadowPass().setOneTapFilter(false);
    // Taken after the render, which sets the projection's aspect ratio from the target.
    lastView_ = scene.camera.state().view;
    lastProjection_ = scene.camera.state().projection;
}

void RestingDetail::present(render::DefaultFramebufferTarget& window) {
    if (drewReduced_) {
        reduced_->copyToWindow(window.width(), window.height());
    } else if (drewOffscreen_) {
        offscreen_->copyToWindow();
    } else {
        window.bind();
    }
}

} // namespace shadelab::viewer
