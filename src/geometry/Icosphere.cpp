// SPDX-License-Identifier: MIT
#include <stdexcept>

#include "geometry/Shapes.h"
#include "geometry/SphericalSurface.h"

namespace shadelab::geometry {

MeshData makeIcosphere(const IcosphereDesc& desc) {
    if (desc.subdivisions < 0 || desc.subdivisions > 8) {
        throw std::invalid_argument("icosphere needs 0 <= subdivisions <= 8");
    }
    const IndexedSurface sphere = subdividedIcosahedron(desc.subdivisions);
    // On the unit sphere the position is its own normal.
    return withSphericalUvs(sphere, sphere.positions, sphere.positions);
}

} // namespace shadelab::geometry
