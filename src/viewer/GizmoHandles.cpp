// SPDX-License-Identifier: MIT
#include "viewer/GizmoHandles.h"

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

namespace shadelab::viewer {
namespace {

constexpr int ringSegments = 64;
constexpr double lineWidth = 3.0, outlineWidth = 2.0;      // pixels
constexpr double arrowLength = 12.0, arrowHalfWidth = 5.0; // pixels
constexpr double boxHalf = 5.0;                            // pixels
constexpr double planeNear = 0.3, planeFar = 0.5;          // of a handle's length
// An arrow or a box this near to pointing at the eye, or a square this near to edge on, is
// not drawn: it would lie over the other handles, and a drag of it decides little.
constexpr double endOnCosine = 0.95, edgeOnCosine = 0.15;

using gizmo::pixelOf;

constexpr double minimumFillArea = 4.0; // square pixels

double signedArea(const std::vector<glm::dvec2>& polygon) {
    double twice = 0.0;
    for (std::size_t i = 0; i < polygon.size(); ++i) {
        const glm::dvec2& a = polygon[i];
        const glm::dvec2& b = polygon[(i + 1) % polygon.size()];
        twice += a.x * b.y - a.y * b.x;
    }
    return twice * 0.5;
}

// Anticlockwise in normalised device coordinates, so culling, if on, keeps it.
void triangle(std::vector<glm::vec3>& out, scene::ImageSize size, glm::dvec2 a, glm::dvec2 b,
              glm::dvec2 c) {
    const auto ndc = [&](const glm::dvec2& p) {
        return glm::vec3(static_cast<float>(2.0 * p.x / size.width - 1.0),
                         static_cast<float>(1.0 - 2.0 * p.y / size.height), 0.0f);
    };
    glm::vec3 pa = ndc(a), pb = ndc(b), pc = ndc(c);
    const float turn = (pb.x - pa.x) * (pc.y - pa.y) - (pb.y - pa.y) * (pc.x - pa.x);
    if (turn < 0.0f) {
        std::swap(pb, pc);
    }
    out.insert(out.end(), {pa, pb, pc});
}

void quad(std::vector<glm::vec3>& out, scene::ImageSize size, glm::dvec2 a, glm::dvec2 b,
          glm::dvec2 c, glm::dvec2 d) {
    triangle(out, size, a, b, c);
    triangle(out, size, a, c, d);
}

void segment(std::vector<glm::vec3>& out, scene::ImageSize size, glm::dvec2 a, glm::dvec2 b,
             double width) {
    const glm::dvec2 along = b - a;
    const double length = glm::length(along);
    if (length <= 0.0) {
        return;
    }
    const glm::dvec2 side = glm::dvec2(-along.y, along.x) / length * (width * 0.5);
    quad(out, size, a - side, b - side, b + side, a + side);
}

} // namespace

std::array<std::optional<HandleShape>, 6> handleShapes(const ObjectGizmo::Frame& frame,
                                                       const glm::mat4& viewProjection,
                                                       scene::ImageSize size, GizmoMode mode) {
    std::array<std::optional<HandleShape>, 6> shapes;
    const auto centre = pixelOf(viewProjection, size, frame.centre);
    if (!centre || mode == GizmoMode::Hidden) {
        return shapes;
    }
    for (int i = 0; i < 3; ++i) {
        const glm::dvec3& axis = frame.axes[static_cast<std::size_t>(i)];
        if (mode == GizmoMode::Rotate) {
            // The ring about the axis: a circle of the handle's length in the plane across it.
            const glm::dvec3 u = gizmo::perpendicular(axis), v = glm::cross(axis, u);
            HandleShape ring{
                .line = {}, .closed = true, .arrow = false, .box = false, .fill = false};
            for (int k = 0; k < ringSegments; ++k) {
                const double a = 2.0 * glm::pi<double>() * k / ringSegments;
                const auto p =
                    pixelOf(viewProjection, size,
                            frame.centre + frame.length * (std::cos(a) * u + std::sin(a) * v));
                if (!p) {
                    ring.line.clear();
                    break;
                }
                ring.line.push_back(*p);
            }
            if (!ring.line.empty()) {
                shapes[static_cast<std::size_t>(i)] = ring;
            }
            continue;
        }
        const auto tip = pixelOf(viewProjection, size, frame.centre + frame.length * axis);
        if (!tip || std::abs(glm::dot(axis, frame.toEye)) > endOnCosine) {
            continue;
        }
        shapes[static_cast<std::size_t>(i)] = HandleShape{.line = {*centre, *tip},
                                                          .closed = false,
                                                          .arrow = mode == GizmoMode::Translate,
                                                          .box = mode == GizmoMode::Scale,
                                                          .fill = false};
    }
    if (mode != GizmoMode::Translate) {
        return shapes;
    }
    for (int k = 0; k < 3; ++k) {
        const glm::dvec3& u = frame.axes[static_cast<std::size_t>((k + 1) % 3)];
        const glm::dvec3& v = frame.axes[static_cast<std::size_t>((k + 2) % 3)];
        if (std::abs(glm::dot(frame.axes[static_cast<std::size_t>(k)], frame.toEye)) <
            edgeOnCosine) {
            continue;
        }
        HandleShape square{.line = {}, .closed = true, .arrow = false, .box = false, .fill = true};
        for (const auto& [a, b] : {std::pair{planeNear, planeNear},
                                   {planeFar, planeNear},
                                   {planeFar, planeFar},
                                   {planeNear, planeFar}}) {
            const auto p =
                pixelOf(viewProjection, size, frame.centre + frame.length * (a * u + b * v));
            if (!p) {
                square.line.clear();
                break;
            }
            square.line.push_back(*p);
        }
        if (square.line.size() == 4) {
            shapes[static_cast<std::size_t>(ObjectGizmo::planeHandle + k)] = square;
        }
    }
    return shapes;
}

double distanceToHandle(const HandleShape& shape, const glm::dvec2& p) {
    const std::size_t n = shape.line.size();
    double nearest = 1e30;
    for (std::size_t i = 0; i + 1 < n || (shape.closed && i < n); ++i) {
        nearest =
            std::min(nearest, gizmo::distanceToSegment(p, shape.line[i], shape.line[(i + 1) % n]));
    }
    if (shape.box && n > 0) {
        const glm::dvec2 d = glm::abs(p - shape.line.back());
        nearest = std::min(nearest, std::max(0.0, std::max(d.x, d.y) - boxHalf));
    }
    if (shape.fill && n >= 3 && std::abs(signedArea(shape.line)) > minimumFillArea) {
        // Inside the convex square when p lies on one side of every edge (a square seen
        // edge on has no inside).
        int positive = 0, negative = 0;
        for (std::size_t i = 0; i < n; ++i) {
            const glm::dvec2 a = shape.line[i], b = shape.line[(i + 1) % n];
            const double turn = (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
            (turn >= 0.0 ? positive : negative) += 1;
        }
        if (positive == 0 || negative == 0) {
            nearest = 0.0;
        }
    }
    return nearest;
}

std::vector<glm::vec3> handleTriangles(const HandleShape& shape, scene::ImageSize size) {
    std::vector<glm::vec3> out;
    const std::size_t n = shape.line.size();
    if (n < 2) {
        return out;
    }
    const double width = shape.fill ? outlineWidth : lineWidth;
    std::vector<glm::dvec2> line = shape.line;
    if (shape.arrow) {
        // The shaft stops where the arrowhead starts.
        const glm::dvec2 tip = line.back(), base = line.front();
        const glm::dvec2 along = glm::normalize(tip - base);
        const glm::dvec2 side(-along.y, along.x);
        const glm::dvec2 back = tip - along * arrowLength;
        line.back() = back;
        triangle(out, size, tip, back + side * arrowHalfWidth, back - side * arrowHalfWidth);
    }
    for (std::size_t i = 0; i + 1 < n || (shape.closed && i < n); ++i) {
        segment(out, size, line[i], line[(i + 1) % n], width);
    }
    if (shape.box) {
        const glm::dvec2 c = line.back();
        quad(out, size, c + glm::dvec2(-boxHalf, -boxHalf), c + glm::dvec2(boxHalf, -boxHalf),
             c + glm::dvec2(boxHalf, boxHalf), c + glm::dvec2(-boxHalf, boxHalf));
    }
    return out;
}

} // namespace shadelab::viewer
