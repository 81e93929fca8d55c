// SPDX-License-Identifier: MIT
#pragma once
// Triangulating one OBJ polygon, convex or concave, by ear clipping on its best-fit plane.
//
// The plane is Newell's: its normal is the polygon's area vector, so a polygon that is not
// quite flat (a CAD outline, a Blender n-gon cap after a modifier) is projected onto the plane
// it is closest to, and the triangles keep the file's winding. An ear is a corner whose
// triangle turns the polygon's way and holds no other corner; only reflex corners can lie in
// one, so they alone are kept in a uniform grid and tested.
//
// Cost is bounded for hostile input: every ear test, grid cell and corner visited counts
// towards a work limit linear in the corner count. A polygon that is not simple (it crosses
// itself) has no ear somewhere; past a full round without one, or past the work limit, the
// rest is clipped at convex corners, then at any corner, so every polygon of n corners ends in
// at most n - 2 triangles in time linear in n.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

namespace shadelab::geometry {

struct PolygonTriangles {
    std::vector<std::uint32_t> corners; // three indices into the polygon's corners a triangle
    bool exact = true;                  // false: not simple (or past the work limit)
};

// The ear tests one file may spend in all (ObjLoader): about 1 s at the slowest measured rate
// (docs/security.md), far beyond what real files use (a convex polygon is not charged at all).
// Past it, the file's polygons are clipped at convex corners without the test.
inline constexpr std::size_t maxTriangulationWorkPerFile = std::size_t{1} << 26;

// Corners in file order. Straight corners (on the line between their neighbours) are dropped
// without a triangle; a polygon without area (all corners on one line) is fanned. `workLeft`
// is a budget shared by the polygons of a file; what this one spends is taken from it.
PolygonTriangles triangulatePolygon(std::span<const glm::vec3> corners, std::size_t& workLeft);
PolygonTriangles triangulatePolygon(std::span<const glm::vec3> corners);

} // namespace shadelab::geometry
