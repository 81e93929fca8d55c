// SPDX-License-Identifier: MIT
#include <array>

#include <glm/geometric.hpp>

#include "geometry/Meshes.h"

namespace shadelab::geometry {

MeshData makeCube() {
    struct Face {
        glm::vec3 normal, u, v; // cross(u, v) == normal, so (0,1,2) is counter-clockwise outside
    };
    const std::array<Face, 6> faces{{
        {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}},
        {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
        {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}},
        {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
        {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},
        {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
    }};
    MeshData mesh;
    for (const Face& f : faces) {
        const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
        const std::array<glm::vec2, 4> corners{{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}};
        for (const glm::vec2& c : corners) {
            mesh.vertices.push_back(
                {f.normal + c.x * f.u + c.y * f.v, f.normal, f.u, (c + 1.0f) * 0.5f});
        }
        mesh.indices.insert(mesh.indices.end(),
                            {base, base + 1, base + 2, base, base + 2, base + 3});
    }
    return mesh;
}

} // namespace shadelab::geometry
