// SPDX-License-Identifier: MIT
#pragma once
// Moving the scene's lights in the viewer (docs/viewer.md, Lights): which light is selected,
// a small marker at each point and spot light (M shows them), and dragging a marker so that
// the light stays under the cursor, in the plane through it that faces the camera.
//
// Every edit goes through scene::moveLight (scene/SceneEdits.h) and LightSet::set, so the Observer
// uploads the moved light once, and Ctrl+S writes it like any other light. The flashlight is the
// camera's and is never moved here.

#include <cstddef>
#include <optional>
#include <vector>

#include <glm/vec3.hpp>

#include "render/OverlayPass.h"
#include "scene/Scene.h"

namespace shadelab::viewer {

class LightEditor {
public:
    // A press this near a marker's centre, in pixels, grabs its light.
    static constexpr double grabRadiusPixels = 8.0;
    // Markers are squares of 2 * half + 1 pixels; the selected light's is larger.
    static constexpr int markerHalfPixels = 4;
    static constexpr int selectedMarkerHalfPixels = 6;
    static constexpr glm::vec3 markerColor{1.0f, 0.9f, 0.2f};
    static constexpr glm::vec3 selectedMarkerColor{1.0f, 0.45f, 0.05f};

    int selected() const { return selected_; }
    void select(int index) { selected_ = index; }
    void toggleMarkers() { markers_ = !markers_; }
    bool showsMarkers() const { return markers_; }
    // A new scene: its lights are other ones.
    void forget() {
        selected_ = -1;
        drag_.reset();
    }

    // Where a light's marker is: framebuffer pixel coordinates (x right, y down, (0, 0) the
    // top-left corner, pixel centres at +0.5) and the window depth, or none behind the eye or
    // for a light without a place (directional, flashlight).
    struct Projected {
        double x = 0.0, y = 0.0, depth = 0.0;
    };
    static std::optional<Projected> project(const scene::Scene& scene, scene::ImageSize size,
                                            std::size_t light);

    // With markers shown, the nearest point or spot light whose marker is within
    // grabRadiusPixels of (x, y); it becomes the selected one and its drag begins.
    bool grab(const scene::Scene& scene, scene::ImageSize size, double x, double y);
    bool dragging() const { return drag_.has_value(); }
    // Moves the grabbed light to stay under the cursor at (x, y).
    void dragTo(scene::Scene& scene, scene::ImageSize size, double timeSeconds, double x, double y);
    void release() { drag_.reset(); }

    void drawMarkers(const scene::Scene& scene, scene::ImageSize size);

private:
    int selected_ = -1;
    bool markers_ = false;
    struct Drag {
        std::size_t light = 0;
        double offsetX = 0.0, offsetY = 0.0; // marker minus cursor at the press
        double depth = 0.0;                  // the light's window depth, kept while dragging
    };
    std::optional<Drag> drag_;
    std::unique_ptr<render::OverlayPass> overlay_; // made when markers are first drawn
};

} // namespace shadelab::viewer
