// SPDX-License-Identifier: MIT
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "geometry/Meshes.h"

namespace shadelab::geometry {

MeshData makeTorus(const TorusDesc& desc) {
    if (desc.rings < 3 || desc.sides < 3 || !(desc.minorRadius > 0.0f) ||
        !(desc.majorRadius > desc.minorRadius)) {
        throw std::invalid_argument(
            "torus needs rings >= 3, sides >= 3 and 0 < minorRadius < majorRadius");
    }
    MeshData mesh;
    // Row and column 0 are duplicated at the end, so u and v each run the full 0..1.
    for (int ring = 0; ring <= desc.rings; ++ring) {
        const double phi = 2.0 * std::numbers::pi * ring / desc.rings;
        const glm::vec3 radial(static_cast<float>(std::sin(phi)), 0.0f,
                               static_cast<float>(std::cos(phi)));
        for (int side = 0; side <= desc.sides; ++side) {
            // theta = 0 is the outer equator (v = 0.5), v = 0 the inner one; v grows over the
            // top on the outside, so it points up where the torus is usually seen.
            const double theta = 2.0 * std::numbers::pi * side / desc.sides - std::numbers::pi;
            const glm::vec3 n = static_cast<float>(std::cos(theta)) * radial +
                                glm::vec3(0.0f, static_cast<float>(std::sin(theta)), 0.0f);
            Vertex v;
            v.position = desc.majorRadius * radial + desc.minorRadius * n;
            v.normal = n;
            v.uv = {static_cast<float>(ring) / desc.rings, static_cast<float>(side) / desc.sides};
            mesh.vertices.push_back(v);
        }
    }
    const int column = desc.sides + 1;
    auto index = [&](int ring, int side) {
        return static_cast<std::uint32_t>(ring * column + side);
    };
    for (int ring = 0; ring < desc.rings; ++ring) {
        for (int side = 0; side < desc.sides; ++side) {
            // dP/du x dP/dv points outwards, so (a, b, c) in the (u, v) plane is CCW outside.
            const std::uint32_t a = index(ring, side), b = index(ring + 1, side);
            const std::uint32_t c = index(ring + 1, side + 1), d = index(ring, side + 1);
            mesh.indices.insert(mesh.indices.end(), {a, b, c, a, c, d});
        }
    }
    computeTangentsFromUvs(mesh);
    return mesh;
}

} // namespace shadelab::geometry
