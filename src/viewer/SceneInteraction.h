// SPDX-License-Identifier: MIT
#pragma once
// What the mouse does to the scene in the viewer (docs/viewer.md, Mouse): a left click selects
// the object under the cursor, a right click plants the scene's plant on the surface there,
// Delete removes the selection, and B shows the selected object's Bezier curve and control
// polygon. Clicks are answered by the pick pass (render/PickPass), the same as `shadelab pick`.

#include <cstdint>
#include <memory>
#include <string>

#include "render/OverlayPass.h"
#include "render/PickPass.h"
#include "scene/Scene.h"

namespace shadelab::viewer {

class SceneInteraction {
public:
    // A press and release this many pixels apart or less is a click, not a drag.
    static constexpr double clickSlopPixels = 4.0;

    // Pixel (x, y) of the framebuffer, (0, 0) the top left. Returns a line for the console,
    // e.g. "selected east (object 0)".
    std::string leftClick(scene::Scene& scene, scene::ImageSize size, double timeSeconds, int x,
                          int y);
    std::string rightClick(scene::Scene& scene, scene::ImageSize size, double timeSeconds, int x,
                           int y);
    std::string deleteSelected(scene::Scene& scene);
    void toggleCurves() { showCurves_ = !showCurves_; }
    bool showsCurves() const { return showCurves_; }

    // The renderer's GPU meshes, which the pick pass and the outline draw too; another cache
    // (a new renderer) makes the passes anew.
    void setMeshes(const std::shared_ptr<render::MeshCache>& meshes) {
        if (meshes != meshes_) {
            meshes_ = meshes;
            pick_.reset();
            overlay_.reset();
        }
    }

    // A new scene: nothing of the old one stays selected.
    void forget() {
        selected_ = -1;
        pick_.reset();
        overlay_.reset();
    }
    int selected() const { return selected_; }
    // Undo and redo put back what was selected (-1: nothing).
    void select(int index) { selected_ = index; }

    // The outline of the selection and, with B, its curve; over the finished frame, as the
    // renderer's `frame` placed it.
    void drawOverlay(const scene::Scene& scene, const scene::Frame& frame);

private:
    std::optional<render::PickHit> pick(scene::Scene& scene, scene::ImageSize size,
                                        double timeSeconds, int x, int y);

    std::shared_ptr<render::MeshCache> meshes_;
    std::unique_ptr<render::PickPass> pick_;       // made at the first click
    std::unique_ptr<render::OverlayPass> overlay_; // made at the first selection
    int selected_ = -1;
    bool showCurves_ = false;
    std::uint32_t nextPlantSeed_ = 1; // each plant differs, the same in every run
};

} // namespace shadelab::viewer
