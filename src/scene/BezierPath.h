// SPDX-License-Identifier: MIT
#pragma once
// A piecewise cubic Bezier curve traversed over time, the maths of the `bezier` transform step
// (SCENE_FORMAT.md, "Moving along a Bezier curve"). No GL and no scene file: the loader and the
// step build on it, and the viewer can draw its control polygon from points().
//
// 3n + 1 control points make n cubic segments; segment k uses points 3k .. 3k + 3, so
// neighbouring segments share an end point and the curve is continuous.

#include <cstddef>
#include <utility>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

namespace shadelab::scene {

class BezierPath {
public:
    // Throws std::invalid_argument unless points.size() == 3n + 1 with n >= 1 and period > 0.
    BezierPath(std::vector<glm::dvec3> points, double periodSeconds, bool loop);

    // s in [0, 1] at time t: t / period, wrapped (s - floor(s)) when looping, else clamped.
    double parameterAt(double timeSeconds) const;
    // The point and the derivative dP/ds at s in [0, 1].
    glm::dvec3 position(double s) const;
    glm::dvec3 derivative(double s) const;
    // A rotation whose columns are the object's x, y and z axes: z along the tangent, y as
    // close to world +y as the tangent allows. Where the tangent is vertical, x is world +x;
    // where the curve stands still (coincident control points), the tangent is taken from the
    // nearby curve, and a curve that is one point gives the identity.
    glm::dmat3 frame(double s) const;

    std::size_t segmentCount() const { return (points_.size() - 1) / 3; }
    const std::vector<glm::dvec3>& points() const { return points_; }
    double periodSeconds() const { return period_; }
    bool loops() const { return loop_; }

private:
    // The segment k = min(floor(s n), n - 1) and u = s n - k.
    std::pair<std::size_t, double> locate(double s) const;

    std::vector<glm::dvec3> points_;
    double period_;
    bool loop_;
};

} // namespace shadelab::scene
