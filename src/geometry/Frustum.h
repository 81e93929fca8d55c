// SPDX-License-Identifier: MIT
#pragma once
// The surface of revolution that the cylinder, the cone and the plants' trunks share: a tube
// around the y axis whose radius runs linearly from the bottom to the top, with optional discs
// closing its ends. Not part of the scene format; Shapes.h and Plants.h build on it.

#include "geometry/MeshData.h"

namespace shadelab::geometry {

struct FrustumDesc {
    int slices = 32;
    float bottomY = -1.0f, topY = 1.0f;
    float bottomRadius = 1.0f, topRadius = 1.0f; // top 0 gives a cone, with one apex per slice
    bool capBottom = true, capTop = true;        // a cap of radius 0 is never built
};
// Side: 2 * slices triangles (slices when topRadius is 0), plus slices per cap.
// u = atan2(x, z) / 2pi, v = (y - bottomY) / (topY - bottomY); caps are mapped as seen from
// outside, like the cube's +-y faces. Tangents come from the uvs.
MeshData makeFrustum(const FrustumDesc& desc);

} // namespace shadelab::geometry
