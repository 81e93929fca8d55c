// SPDX-License-Identifier: MIT
#pragma once
// The object gizmo's geometry (docs/viewer.md, The object gizmo), pure functions without GL or
// state so the tests check them by hand: the ray under a pixel, the point of an axis nearest
// to it, where it meets a plane, the angle of a point about an axis, snapping, and the pixel
// distances that decide which handle a press takes.

#include <optional>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "scene/Scene.h"

namespace shadelab::viewer::gizmo {

struct Ray {
    glm::dvec3 origin{0.0};
    glm::dvec3 direction{0.0, 0.0, -1.0}; // unit length
};

// The ray from the near plane through framebuffer pixel (x, y) (x right, y down, (0, 0) the
// top-left corner) of a camera with `viewProjection`.
Ray rayThroughPixel(const glm::mat4& viewProjection, scene::ImageSize size, double x, double y);

// Where world point `p` shows: framebuffer pixel (x, y) as above; none behind the eye.
std::optional<glm::dvec2> pixelOf(const glm::mat4& viewProjection, scene::ImageSize size,
                                  const glm::dvec3& p);

// The s for which origin + s·axis (axis of unit length) is the point of that line nearest to
// the ray; none when they run (nearly) parallel and the nearest point is undecided.
std::optional<double> nearestOnAxis(const Ray& ray, const glm::dvec3& origin,
                                    const glm::dvec3& axis);

// Where the ray meets the plane through `point` with `normal`; none when it runs (nearly)
// along the plane or the plane lies behind it.
std::optional<glm::dvec3> hitPlane(const Ray& ray, const glm::dvec3& point,
                                   const glm::dvec3& normal);

// The angle in radians of `p` about `axis` (unit) through `centre`, counter-clockwise seen
// from the axis' tip, measured from `reference` (perpendicular to the axis).
double angleAbout(const glm::dvec3& p, const glm::dvec3& centre, const glm::dvec3& axis,
                  const glm::dvec3& reference);

// `angle` brought into (-pi, pi].
double wrapAngle(double angle);

// The multiple of `step` nearest to `value`.
double snap(double value, double step);

// Pixel distance from p to the segment from a to b.
double distanceToSegment(const glm::dvec2& p, const glm::dvec2& a, const glm::dvec2& b);

// A unit vector perpendicular to unit `axis`: a reference direction for angleAbout().
glm::dvec3 perpendicular(const glm::dvec3& axis);

} // namespace shadelab::viewer::gizmo
