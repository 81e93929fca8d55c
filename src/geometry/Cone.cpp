// SPDX-License-Identifier: MIT
#include <stdexcept>

#include "geometry/Frustum.h"
#include "geometry/Shapes.h"

namespace shadelab::geometry {

MeshData makeCone(const ConeDesc& desc) {
    if (desc.slices < 3) {
        throw std::invalid_argument("cone needs slices >= 3");
    }
    return makeFrustum({.slices = desc.slices,
                        .bottomY = -1.0f,
                        .topY = 1.0f,
                        .bottomRadius = 1.0f,
                        .topRadius = 0.0f,
                        .capBottom = desc.capped,
                        .capTop = false});
}

} // namespace shadelab::geometry
