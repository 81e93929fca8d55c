// SPDX-License-Identifier: MIT
#pragma once
// The gizmo's handles as they show on screen, in framebuffer pixels: the one description from
// which ObjectGizmo both picks (which handle a press is on) and draws, so what is drawn is
// exactly what can be grabbed.

#include <array>
#include <optional>
#include <vector>

#include <glm/vec2.hpp>

#include "viewer/ObjectGizmo.h"

namespace shadelab::viewer {

struct HandleShape {
    std::vector<glm::dvec2> line; // a polyline: an arrow's or a box's shaft, a ring
    bool closed = false;          // a ring, or a plane's square (then `line` is its outline)
    bool arrow = false;           // an arrowhead at the line's end
    bool box = false;             // a box at the line's end
    bool fill = false;            // a plane's square: inside it counts as on it
};

// Handle i of the frame in `mode` (0-2 the axes, 3-5 the planes); none where it does not exist
// in this mode or cannot be seen (an axis pointing at the eye, behind the eye).
std::array<std::optional<HandleShape>, 6> handleShapes(const ObjectGizmo::Frame& frame,
                                                       const glm::mat4& viewProjection,
                                                       scene::ImageSize size, GizmoMode mode);

// How far pixel p is from the handle (0 inside a plane's square).
double distanceToHandle(const HandleShape& shape, const glm::dvec2& p);

// Filled triangles in normalised device coordinates (three points each) that draw the handle.
std::vector<glm::vec3> handleTriangles(const HandleShape& shape, scene::ImageSize size);

} // namespace shadelab::viewer
