// SPDX-License-Identifier: MIT
#pragma once
// Angle-weighted vertex normals with a crease angle, for OBJ files loaded with
// "normals": "smooth" (docs/scene-format.md).
//
// At each corner of each triangle the normal is the sum of the face normals of the triangles
// around that corner's position, each weighted by the triangle's angle there (Thürmer and
// Wüthrich's weighting: a fan of thin triangles counts no more than one wide one), over only
// the triangles whose face normal is within `creaseDegrees` of this triangle's. So a cube with a
// 60 degree crease keeps its six flat faces, and a tessellated sphere turns smooth.

#include "geometry/MeshData.h"

namespace shadelab::geometry {

// The default of "creaseDegrees", chosen by measurement (docs/scene-format.md): low-poly
// organic meshes have a fifth to two fifths of their edges over 30 degrees but about 1 % over
// 60, while the edges meant sharp (a cube's, a cylinder's rim, the vase's lip) are 90.
inline constexpr float defaultCreaseDegrees = 60.0f;

// Replaces every vertex normal of `mesh`. Vertices at the same position (bit for bit) share in
// each other's faces whatever their uvs, so an OBJ's uv seam stays smooth. A corner whose
// normal, uv and position equal another's shares its vertex; the rest get their own. Tangents
// are left as they were: the caller recomputes them from the new normals.
void smoothNormals(MeshData& mesh, float creaseDegrees = defaultCreaseDegrees);

} // namespace shadelab::geometry
