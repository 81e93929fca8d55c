// SPDX-License-Identifier: MIT
#pragma once
// The icosphere's two stages, shared with the plants' crowns, which displace the sphere before
// the second stage: a subdivided icosahedron as shared vertices, then the split into a
// MeshData with the sphere's uv mapping (which needs its own vertices along the seam and at
// the poles). Not part of the scene format.

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "geometry/MeshData.h"

namespace shadelab::geometry {

struct IndexedSurface {
    std::vector<glm::vec3> positions;   // shared by every triangle that meets there
    std::vector<std::uint32_t> indices; // three per triangle, counter-clockwise outside
};

// Unit vectors; the poles (0, +-1, 0) are vertices. 20 * 4^subdivisions triangles.
IndexedSurface subdividedIcosahedron(int subdivisions);

// Per shared vertex: the sum of its triangles' area-weighted normals, normalised. Used where a
// surface has no analytic normal (a displaced sphere).
std::vector<glm::vec3> areaWeightedNormals(const IndexedSurface& surface);

// One MeshData vertex per (shared vertex, side of the seam), and one per triangle at a pole,
// whose u is its triangle's. uv comes from `sphere.positions` (unit directions) by the
// sphere's mapping, scaled into [vMin, vMax] in v; position and normal from the arguments,
// tangents from the uvs.
MeshData withSphericalUvs(const IndexedSurface& sphere, const std::vector<glm::vec3>& positions,
                          const std::vector<glm::vec3>& normals, float vMin = 0.0f,
                          float vMax = 1.0f);

} // namespace shadelab::geometry
