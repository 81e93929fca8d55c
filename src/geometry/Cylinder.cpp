// SPDX-License-Identifier: MIT
#include <stdexcept>

#include "geometry/Frustum.h"
#include "geometry/Shapes.h"

namespace shadelab::geometry {

MeshData makeCylinder(const CylinderDesc& desc) {
    if (desc.slices < 3) {
        throw std::invalid_argument("cylinder needs slices >= 3");
    }
    return makeFrustum({.slices = desc.slices,
                        .bottomY = -1.0f,
                        .topY = 1.0f,
                        .bottomRadius = 1.0f,
                        .topRadius = 1.0f,
                        .capBottom = desc.capped,
                        .capTop = desc.capped});
}

} // namespace shadelab::geometry
