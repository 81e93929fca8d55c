// SPDX-License-Identifier: MIT
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "geometry/Meshes.h"

namespace shadelab::geometry {

MeshData makeSphere(const SphereDesc& desc) {
    if (desc.slices < 3 || desc.stacks < 2) {
        throw std::invalid_argument("sphere needs slices >= 3 and stacks >= 2");
    }
    MeshData mesh;
    const int ringLength = desc.slices + 1; // the seam column is duplicated so u runs 0..1
    for (int stack = 0; stack <= desc.stacks; ++stack) {
        const double theta = std::numbers::pi * stack / desc.stacks; // 0 at the north pole (+y)
        for (int slice = 0; slice <= desc.slices; ++slice) {
            const double phi = 2.0 * std::numbers::pi * slice / desc.slices;
            const glm::vec3 n(static_cast<float>(std::sin(theta) * std::sin(phi)),
                              static_cast<float>(std::cos(theta)),
                              static_cast<float>(std::sin(theta) * std::cos(phi)));
            Vertex v;
            v.position = n; // unit sphere: the position is its own normal
            v.normal = n;
            v.tangent = fallbackTangent(n); // (n.z, 0, -n.x) normalised, as SCENE_FORMAT.md says
            // SCENE_FORMAT.md: u = atan2(x, z) / 2 pi, so u = 0 on the +z meridian and grows
            // towards +x; v = 1 - theta / pi, so the north pole is the image's top row.
            v.uv = {static_cast<float>(slice) / desc.slices,
                    1.0f - static_cast<float>(stack) / desc.stacks};
            mesh.vertices.push_back(v);
        }
    }
    auto index = [&](int stack, int slice) {
        return static_cast<std::uint32_t>(stack * ringLength + slice);
    };
    for (int stack = 0; stack < desc.stacks; ++stack) {
        for (int slice = 0; slice < desc.slices; ++slice) {
            const std::uint32_t a = index(stack, slice), b = index(stack + 1, slice);
            const std::uint32_t c = index(stack + 1, slice + 1), d = index(stack, slice + 1);
            // At the poles one edge of the quad collapses to a point; emit only the
            // non-degenerate half so every triangle has area.
            if (stack != 0) {
                mesh.indices.insert(mesh.indices.end(), {a, c, d});
            }
            if (stack != desc.stacks - 1) {
                mesh.indices.insert(mesh.indices.end(), {a, b, c});
            }
        }
    }
    return mesh;
}

} // namespace shadelab::geometry
