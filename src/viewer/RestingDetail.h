// SPDX-License-Identifier: MIT
#pragma once
// Cheap frames while something moves, `render`'s frames at rest (docs/viewer.md, docs/
// performance.md). While the camera moves or an edit is under way, a frame is drawn with level
// of detail and one sample per pixel, straight into the window. The first frame, and every
// frame once nothing moves, is full detail at the window's sample count (`view`'s default 4),
// drawn into a multisampled framebuffer and resolved into the window: a resting window shows
// what `render --samples N` makes, and a drag through the forest costs what `--samples 1`
// does.

#include <memory>
#include <optional>

#include <glm/mat4x4.hpp>

#include "render/RenderTarget.h"
#include "render/Renderer.h"
#include "viewer/ViewerCommand.h"

namespace shadelab::viewer {

class RestingDetail {
public:
    // `restingSamples`: MSAA at rest (1: none, the window's own pixels at every frame).
    explicit RestingDetail(int restingSamples) : restingSamples_(restingSamples) {}

    // Something other than the camera is being changed continuously (a light dragged, a panel
    // slider held): the next frame moves.
    void noteEdit() { edited_ = true; }
    // Calls noteEdit() for a command that is one step of a continuous edit. A discrete one (a
    // key, a click, a save) leaves the next frame at rest: drawn once, it may as well be the
    // full picture, and the window then never flickers between the two.
    void noteCommand(const ViewerCommand& command);
    // Calls noteEdit() while the panel has an item held (a slider dragged), whose edits reach
    // the scene without a command.
    void notePanel();

    // Draws `scene` with the renderer's own options, except that LOD is on only while moving,
    // and leaves bound the target the overlay draws into (the window, or the multisampled
    // framebuffer at rest).
    void render(render::Renderer& renderer, const scene::Scene& scene,
                render::DefaultFramebufferTarget& window, double timeSeconds);
    // After the overlay: the resting frame resolved into the window, which is then bound.
    void present(render::DefaultFramebufferTarget& window);

    bool moving() const { return moving_; }
    int samplesLastFrame() const { return drewOffscreen_ ? restingSamples_ : 1; }

private:
    int restingSamples_;
    std::optional<glm::mat4> lastView_, lastProjection_; // after the last frame's render
    bool edited_ = false;
    bool moving_ = false;
    bool drewOffscreen_ = false;
    std::unique_ptr<render::FramebufferTarget> offscreen_; // at rest, the window's size
};

} // namespace shadelab::viewer
