// SPDX-License-Identifier: MIT
#include "viewer/GizmoMath.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#include <glm/matrix.hpp>

namespace shadelab::viewer::gizmo {
namespace {

// Below this, lines or a ray and a plane count as parallel: the answer would be a division
// by almost nothing, a handle flying off to infinity.
constexpr double parallel = 1e-6;

} // namespace

Ray rayThroughPixel(const glm::mat4& viewProjection, scene::ImageSize size, double x, double y) {
    const glm::dmat4 inverse = glm::inverse(glm::dmat4(viewProjection));
    const double ndcX = 2.0 * x / size.width - 1.0;
    const double ndcY = 1.0 - 2.0 * y / size.height;
    const glm::dvec4 nearPoint = inverse * glm::dvec4(ndcX, ndcY, -1.0, 1.0);
    const glm::dvec4 farPoint = inverse * glm::dvec4(ndcX, ndcY, 1.0, 1.0);
    const glm::dvec3 a = glm::dvec3(nearPoint) / nearPoint.w;
    const glm::dvec3 b = glm::dvec3(farPoint) / farPoint.w;
    return {a, glm::normalize(b - a)};
}

std::optional<glm::dvec2> pixelOf(const glm::mat4& viewProjection, scene::ImageSize size,
                                  const glm::dvec3& p) {
    const glm::dvec4 clip = glm::dmat4(viewProjection) * glm::dvec4(p, 1.0);
    if (clip.w <= 1e-9) {
        return std::nullopt;
    }
    return glm::dvec2((clip.x / clip.w + 1.0) * 0.5 * size.width,
                      (1.0 - clip.y / clip.w) * 0.5 * size.height);
}

std::optional<double> nearestOnAxis(const Ray& ray, const glm::dvec3& origin,
                                    const glm::dvec3& axis) {
    // The two lines' nearest points: minimise |ray.origin + t·d - origin - s·a|.
    const glm::dvec3 w = ray.origin - origin;
    const double b = glm::dot(ray.direction, axis);
    const double denominator = 1.0 - b * b; // both unit length
    if (denominator < parallel) {
        return std::nullopt;
    }
    const double d = glm::dot(ray.direction, w), e = glm::dot(axis, w);
    return (e - b * d) / denominator;
}

std::optional<glm::dvec3> hitPlane(const Ray& ray, const glm::dvec3& point,
                                   const glm::dvec3& normal) {
    const double along = glm::dot(ray.direction, normal);
    if (std::abs(along) < parallel) {
        return std::nullopt;
    }
    const double t = glm::dot(point - ray.origin, normal) / along;
    if (t < 0.0) {
        return std::nullopt;
    }
    return ray.origin + t * ray.direction;
}

double angleAbout(const glm::dvec3& p, const glm::dvec3& centre, const glm::dvec3& axis,
                  const glm::dvec3& reference) {
    const glm::dvec3 v = p - centre;
    const glm::dvec3 side = glm::cross(axis, reference);
    return std::atan2(glm::dot(v, side), glm::dot(v, reference));
}

double wrapAngle(double angle) {
    const double turn = 2.0 * glm::pi<double>();
    angle = std::fmod(angle, turn);
    if (angle <= -glm::pi<double>()) {
        angle += turn;
    } else if (angle > glm::pi<double>()) {
        angle -= turn;
    }
    return angle;
}

double snap(double value, double step) {
    return step > 0.0 ? std::round(value / step) * step : value;
}

double distanceToSegment(const glm::dvec2& p, const glm::dvec2& a, const glm::dvec2& b) {
    const glm::dvec2 ab = b - a;
    const double length2 = glm::dot(ab, ab);
    const double t = length2 > 0.0 ? std::clamp(glm::dot(p - a, ab) / length2, 0.0, 1.0) : 0.0;
    return glm::length(p - (a + t * ab));
}

glm::dvec3 perpendicular(const glm::dvec3& axis) {
    // Crossed with the world axis it is least aligned with, so the result is never tiny.
    const glm::dvec3 other = std::abs(axis.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    return glm::normalize(glm::cross(axis, other));
}

} // namespace shadelab::viewer::gizmo
