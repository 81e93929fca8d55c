// SPDX-License-Identifier: MIT
#include "viewer/ObjectGizmo.h"

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/matrix.hpp>

#include "viewer/GizmoHandles.h"

namespace shadelab::viewer {
namespace {

constexpr glm::vec3 axisColors[3] = {
    {0.95f, 0.25f, 0.2f}, {0.3f, 0.85f, 0.25f}, {0.25f, 0.5f, 1.0f}};
constexpr glm::vec3 grabbedColor{1.0f, 0.9f, 0.2f};
constexpr double minimumFactor = 0.01; // a scale never reaches 0, which no file may write

glm::mat4 viewProjectionOf(const scene::CameraState& camera) {
    return camera.projection * camera.view;
}

} // namespace

ObjectGizmo::Frame ObjectGizmo::frameOf(const scene::Scene& scene, std::size_t index,
                                        double timeSeconds, const scene::CameraState& camera,
                                        scene::ImageSize size, GizmoMode mode) {
    (void)size;
    const std::vector<glm::mat4> world = scene.worldMatrices(timeSeconds);
    const scene::Object& object = scene.objects[index];
    const glm::dmat4 own(world[index]);
    const glm::dmat4 parent = object.parent >= 0
                                  ? glm::dmat4(world[static_cast<std::size_t>(object.parent)])
                                  : glm::dmat4(1.0);
    Frame frame;
    frame.centre = glm::dvec3(own[3]);
    // Scale boxes follow the object's own axes; arrows, squares and rings its parent's, in
    // which the placement moves and turns it.
    const glm::dmat3 axes = mode == GizmoMode::Scale ? glm::dmat3(own) : glm::dmat3(parent);
    for (int i = 0; i < 3; ++i) {
        const double length = glm::length(axes[i]);
        frame.axes[static_cast<std::size_t>(i)] =
            length > 0.0 ? axes[i] / length : glm::dvec3(i == 0, i == 1, i == 2);
    }
    frame.worldToParent = glm::inverse(glm::dmat3(parent));
    // The same fraction of the window's height at any distance: at view depth d a pixel
    // spans 2 d / (P[1][1] * height) world units.
    const double depth =
        std::max(-(glm::dmat4(camera.view) * glm::dvec4(frame.centre, 1.0)).z, 1e-3);
    frame.length = lengthOfHeight * 2.0 * depth / static_cast<double>(camera.projection[1][1]);
    frame.pivot = glm::vec3(object.transform.matrix(timeSeconds)[3]);
    const glm::dvec3 eye(glm::inverse(glm::dmat4(camera.view))[3]);
    if (glm::length(eye - frame.centre) > 0.0) {
        frame.toEye = glm::normalize(eye - frame.centre);
    }
    return frame;
}

std::optional<int> ObjectGizmo::handleAt(const Frame& frame, const scene::CameraState& camera,
                                         scene::ImageSize size, double x, double y) const {
    const auto shapes = handleShapes(frame, viewProjectionOf(camera), size, mode_);
    std::optional<int> best;
    double bestDistance = pickPixels;
    for (std::size_t i = 0; i < shapes.size(); ++i) {
        if (!shapes[i]) {
            continue;
        }
        // Inside a square counts as half the pick distance, so an arrow over it wins.
        const double d = std::max(distanceToHandle(*shapes[i], {x, y}),
                                  shapes[i]->fill ? pickPixels * 0.5 : 0.0);
        if (d <= bestDistance) {
            bestDistance = d;
            best = static_cast<int>(i);
        }
    }
    return best;
}

bool ObjectGizmo::grab(const scene::Scene& scene, std::size_t index, double timeSeconds,
                       const scene::CameraState& camera, scene::ImageSize size, double x,
                       double y) {
    if (mode_ == GizmoMode::Hidden || index >= scene.objects.size()) {
        return false;
    }
    const Frame frame = frameOf(scene, index, timeSeconds, camera, size, mode_);
    const std::optional<int> handle = handleAt(frame, camera, size, x, y);
    if (!handle) {
        return false;
    }
    Drag drag{.object = index,
              .handle = *handle,
              .frame = frame,
              .start = scene.objects[index].placement,
              .startValue = 0.0,
              .startPoint = glm::dvec3(0.0)};
    drag.start.repivot(frame.pivot); // turns go about the object's origin as it is now
    const gizmo::Ray ray = gizmo::rayThroughPixel(viewProjectionOf(camera), size, x, y);
    const glm::dvec3 axis = frame.axes[static_cast<std::size_t>(*handle % 3)];
    if (mode_ == GizmoMode::Rotate || *handle >= planeHandle) {
        const auto hit = gizmo::hitPlane(ray, frame.centre, axis);
        if (!hit) {
            return false;
        }
        drag.startPoint = *hit;
        drag.startValue = gizmo::angleAbout(*hit, frame.centre, axis, gizmo::perpendicular(axis));
    } else {
        const auto along = gizmo::nearestOnAxis(ray, frame.centre, axis);
        if (!along || (mode_ == GizmoMode::Scale && std::abs(*along) < 1e-6)) {
            return false;
        }
        drag.startValue = *along;
    }
    drag_ = drag;
    return true;
}

std::optional<scene::Placement> ObjectGizmo::dragTo(const scene::CameraState& camera,
                                                    scene::ImageSize size, double x, double y,
                                                    bool snap) const {
    if (!drag_) {
        return std::nullopt;
    }
    const Drag& d = *drag_;
    const gizmo::Ray ray = gizmo::rayThroughPixel(viewProjectionOf(camera), size, x, y);
    const std::size_t i = static_cast<std::size_t>(d.handle % 3);
    const glm::dvec3 axis = d.frame.axes[i];
    scene::Placement placement = d.start;
    if (mode_ == GizmoMode::Translate && d.handle >= planeHandle) {
        const auto hit = gizmo::hitPlane(ray, d.frame.centre, axis);
        if (!hit) {
            return std::nullopt;
        }
        glm::dvec3 move = *hit - d.startPoint;
        if (snap) {
            const glm::dvec3& u = d.frame.axes[(i + 1) % 3];
            const glm::dvec3& v = d.frame.axes[(i + 2) % 3];
            move = gizmo::snap(glm::dot(move, u), moveStep) * u +
                   gizmo::snap(glm::dot(move, v), moveStep) * v;
        }
        placement.offset += glm::vec3(d.frame.worldToParent * move);
    } else if (mode_ == GizmoMode::Translate) {
        const auto along = gizmo::nearestOnAxis(ray, d.frame.centre, axis);
        if (!along) {
            return std::nullopt;
        }
        const double distance = *along - d.startValue;
        const double moved = snap ? gizmo::snap(distance, moveStep) : distance;
        placement.offset += glm::vec3(d.frame.worldToParent * (moved * axis));
    } else if (mode_ == GizmoMode::Rotate) {
        const auto hit = gizmo::hitPlane(ray, d.frame.centre, axis);
        if (!hit) {
            return std::nullopt;
        }
        double angle = gizmo::wrapAngle(
            gizmo::angleAbout(*hit, d.frame.centre, axis, gizmo::perpendicular(axis)) -
            d.startValue);
        if (snap) {
            angle = gizmo::snap(angle, glm::radians(turnStepDegrees));
        }
        // The world turn, seen in the parent's space: L⁻¹ · R · L.
        const glm::dmat3 turn = glm::mat3_cast(glm::angleAxis(angle, axis));
        const glm::dmat3 inParent =
            d.frame.worldToParent * turn * glm::inverse(d.frame.worldToParent);
        placement.rotation =
            glm::normalize(glm::quat(glm::quat_cast(glm::mat3(inParent))) * d.start.rotation);
    } else if (mode_ == GizmoMode::Scale) {
        const auto along = gizmo::nearestOnAxis(ray, d.frame.centre, axis);
        if (!along) {
            return std::nullopt;
        }
        double factor = *along / d.startValue;
        if (snap) {
            factor = gizmo::snap(factor, scaleStep);
        }
        placement.scale[static_cast<glm::length_t>(i)] *=
            static_cast<float>(std::max(factor, snap ? scaleStep : minimumFactor));
    }
    return placement;
}

void ObjectGizmo::draw(const scene::Scene& scene, int selected, double timeSeconds,
                       const scene::CameraState& camera, scene::ImageSize size) {
    if (mode_ == GizmoMode::Hidden || selected < 0 ||
        static_cast<std::size_t>(selected) >= scene.objects.size()) {
        return;
    }
    if (!overlay_) {
        overlay_ = std::make_unique<render::OverlayPass>();
    }
    // Where the object is now, so the handles go with it while it is dragged.
    const Frame frame =
        frameOf(scene, static_cast<std::size_t>(selected), timeSeconds, camera, size, mode_);
    const auto shapes = handleShapes(frame, viewProjectionOf(camera), size, mode_);
    for (std::size_t i = 0; i < shapes.size(); ++i) {
        if (!shapes[i]) {
            continue;
        }
        const bool grabbed = drag_ && static_cast<std::size_t>(drag_->handle) == i;
        overlay_->drawTriangles(handleTriangles(*shapes[i], size), glm::mat4(1.0f),
                                grabbed ? grabbedColor : axisColors[i % 3]);
    }
}

} // namespace shadelab::viewer
