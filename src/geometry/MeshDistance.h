// SPDX-License-Identifier: MIT
#pragma once
// How far apart two tessellations of one surface are, for level of detail (render/Lod.h): the
// largest distance from a vertex or a triangle centre of either mesh to the nearest point of
// the other. That estimates the symmetric Hausdorff distance from below by at most the
// spacing of the samples, which for two levels of one procedural mesh is where they differ
// most: a fine vertex off the coarse mesh's chord, a coarse face's centre inside the fine
// surface. Measured, not bounded from the normals, so a cone's straight sides count as
// straight.

#include "geometry/MeshData.h"

namespace shadelab::geometry {

// In the meshes' own units (object space). 0 for two copies of one mesh; infinity where one
// mesh has triangles and the other none.
float meshDistance(const MeshData& a, const MeshData& b);

// The nearest point of triangle (a, b, c) to p, and its distance.
float pointTriangleDistance(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b,
                            const glm::vec3& c);

} // namespace shadelab::geometry
