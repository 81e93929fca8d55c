// SPDX-License-Identifier: MIT
#pragma once
// The object gizmo (docs/viewer.md, The object gizmo): with an object selected, T, R and S
// show handles at its origin: three arrows and three plane squares that move it, three rings
// that turn it about its origin, three boxes that scale it along its own axes. A left press on
// a handle grabs it; moving the cursor then gives the object's new Placement (scene/Placement.h),
// which the viewer applies as an edit, so undo and Ctrl+S see it. Shift snaps.
//
// Arrows, squares and rings follow the axes of the object's parent (the world's, for an object
// at the top level); boxes follow the object's own. The handles are a fixed fraction of the
// window's height long wherever the object is. The geometry is in GizmoMath.h; this class
// holds the drag and draws the handles with the overlay pass, over everything.

#include <array>
#include <cstddef>
#include <memory>
#include <optional>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "render/OverlayPass.h"
#include "scene/Scene.h"
#include "viewer/GizmoMath.h"
#include "viewer/ViewerCommand.h"

namespace shadelab::viewer {

class ObjectGizmo {
public:
    static constexpr double lengthOfHeight = 0.2; // a handle's length, of the window's height
    static constexpr double pickPixels = 6.0;     // a press this near a handle takes it
    static constexpr double moveStep = 0.25;      // with Shift: units, degrees, factor
    static constexpr double turnStepDegrees = 15.0;
    static constexpr double scaleStep = 0.1;
    // Handles 0-2 are along x, y and z (arrow, ring or box); 3-5 the translate squares in
    // the plane across x, y or z.
    static constexpr int planeHandle = 3;

    GizmoMode mode() const { return mode_; }
    void setMode(GizmoMode mode) {
        mode_ = mode;
        drag_.reset();
    }

    // Where the handles of object `index` are now.
    struct Frame {
        glm::dvec3 centre{0.0};           // the object's origin, in the world
        std::array<glm::dvec3, 3> axes{}; // unit world directions of the handles
        double length = 1.0;              // a handle's length in world units
        glm::dmat3 worldToParent{1.0};    // a world move into the parent's space
        glm::vec3 pivot{0.0f};            // the origin under the file's steps
        glm::dvec3 toEye{0.0, 0.0, 1.0};  // unit, from the centre to the eye
    };
    static Frame frameOf(const scene::Scene& scene, std::size_t index, double timeSeconds,
                         const scene::CameraState& camera, scene::ImageSize size, GizmoMode mode);
    // The handle nearest to pixel (x, y) within pickPixels, if any.
    std::optional<int> handleAt(const Frame& frame, const scene::CameraState& camera,
                                scene::ImageSize size, double x, double y) const;

    // A press at (x, y) on a handle of object `index` takes hold of it.
    bool grab(const scene::Scene& scene, std::size_t index, double timeSeconds,
              const scene::CameraState& camera, scene::ImageSize size, double x, double y);
    bool dragging() const { return drag_.has_value(); }
    std::size_t draggedObject() const { return drag_ ? drag_->object : 0; }
    // The placement that the cursor at (x, y) gives the grabbed object; none when its ray
    // decides nothing (it runs along the axis or the plane).
    std::optional<scene::Placement> dragTo(const scene::CameraState& camera, scene::ImageSize size,
                                           double x, double y, bool snap) const;
    void release() { drag_.reset(); }

    // The handles on object `selected` (none if -1 or hidden), over the finished frame.
    void draw(const scene::Scene& scene, int selected, double timeSeconds,
              const scene::CameraState& camera, scene::ImageSize size);
    void forget() {
        drag_.reset();
        overlay_.reset();
    }

private:
    struct Drag {
        std::size_t object = 0;
        int handle = 0;
        Frame frame;
        scene::Placement start;     // repivoted on the object's origin
        double startValue = 0.0;    // where on the axis, or the angle, at the press
        glm::dvec3 startPoint{0.0}; // where the press met the plane
    };
    GizmoMode mode_ = GizmoMode::Hidden;
    std::optional<Drag> drag_;
    std::unique_ptr<render::OverlayPass> overlay_; // made when the handles are first drawn
};

} // namespace shadelab::viewer
