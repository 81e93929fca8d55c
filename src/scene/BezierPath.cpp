// SPDX-License-Identifier: MIT
#include "scene/BezierPath.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <glm/geometric.hpp>

namespace shadelab::scene {

BezierPath::BezierPath(std::vector<glm::dvec3> points, double periodSeconds, bool loop)
    : points_(std::move(points)), period_(periodSeconds), loop_(loop) {
    if (points_.size() < 4 || (points_.size() - 1) % 3 != 0) {
        throw std::invalid_argument("a Bezier path needs 3n + 1 control points, n >= 1");
    }
    if (!(period_ > 0.0) || !std::isfinite(period_)) {
        throw std::invalid_argument("a Bezier path's period must be > 0");
    }
}

double BezierPath::parameterAt(double timeSeconds) const {
    const double s = timeSeconds / period_;
    return loop_ ? s - std::floor(s) : std::clamp(s, 0.0, 1.0);
}

std::pair<std::size_t, double> BezierPath::locate(double s) const {
    const auto n = static_cast<double>(segmentCount());
    const double scaled = std::clamp(s, 0.0, 1.0) * n;
    // At s = 1 floor gives n, one past the last segment: the end is the last segment's u = 1.
    const double k = std::min(std::floor(scaled), n - 1.0);
    return {static_cast<std::size_t>(k), scaled - k};
}

glm::dvec3 BezierPath::position(double s) const {
    const auto [k, u] = locate(s);
    const glm::dvec3* p = &points_[3 * k];
    const double v = 1.0 - u;
    return v * v * v * p[0] + 3.0 * v * v * u * p[1] + 3.0 * v * u * u * p[2] + u * u * u * p[3];
}

glm::dvec3 BezierPath::derivative(double s) const {
    const auto [k, u] = locate(s);
    const glm::dvec3* p = &points_[3 * k];
    const double v = 1.0 - u;
    const glm::dvec3 dPdu =
        3.0 * (v * v * (p[1] - p[0]) + 2.0 * v * u * (p[2] - p[1]) + u * u * (p[3] - p[2]));
    // u = s n - k, so dP/ds = n dP/du.
    return static_cast<double>(segmentCount()) * dPdu;
}

glm::dmat3 BezierPath::frame(double s) const {
    glm::dvec3 tangent = derivative(s);
    if (glm::length(tangent) < 1e-12) {
        // P1 = P0 (or P2 = P3) stops the curve at a joint: its direction there is that of
        // the curve just beside it.
        const double h = 1e-4;
        tangent = position(std::min(s + h, 1.0)) - position(std::max(s - h, 0.0));
        if (glm::length(tangent) < 1e-12) {
            return glm::dmat3(1.0);
        }
    }
    const glm::dvec3 z = glm::normalize(tangent);
    glm::dvec3 x = glm::cross(glm::dvec3(0.0, 1.0, 0.0), z);
    x = glm::length(x) < 1e-9 ? glm::dvec3(1.0, 0.0, 0.0) : glm::normalize(x);
    const glm::dvec3 y = glm::cross(z, x); // unit, since z and x are orthonormal
    return glm::dmat3(x, y, z);
}

} // namespace shadelab::scene
