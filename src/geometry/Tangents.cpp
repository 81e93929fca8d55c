// SPDX-License-Identifier: MIT
#include <cmath>

#include <glm/geometric.hpp>

#include "geometry/Meshes.h"

namespace shadelab::geometry {

glm::vec3 fallbackTangent(const glm::vec3& normal) {
    const glm::vec3 t = glm::cross(glm::vec3(0.0f, 1.0f, 0.0f), normal);
    const float length = glm::length(t);
    // Near the poles the cross product vanishes; any unit vector orthogonal to y will do.
    if (length < 1e-6f) {
        return {1.0f, 0.0f, 0.0f};
    }
    return t / length;
}

void computeTangentsFromUvs(MeshData& mesh) {
    std::vector<glm::vec3> accumulated(mesh.vertices.size(), glm::vec3(0.0f));
    for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
        const std::uint32_t ia = mesh.indices[i], ib = mesh.indices[i + 1],
                            ic = mesh.indices[i + 2];
        const Vertex& a = mesh.vertices[ia];
        const Vertex& b = mesh.vertices[ib];
        const Vertex& c = mesh.vertices[ic];
        const glm::vec3 e1 = b.position - a.position, e2 = c.position - a.position;
        const glm::vec2 d1 = b.uv - a.uv, d2 = c.uv - a.uv;
        const float det = d1.x * d2.y - d2.x * d1.y;
        if (std::abs(det) < 1e-12f) {
            continue;
        }
        const glm::vec3 dPdu = (e1 * d2.y - e2 * d1.y) / det;
        accumulated[ia] += dPdu;
        accumulated[ib] += dPdu;
        accumulated[ic] += dPdu;
    }
    for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
        Vertex& vertex = mesh.vertices[v];
        const glm::vec3 t =
            accumulated[v] - vertex.normal * glm::dot(vertex.normal, accumulated[v]);
        const float length = glm::length(t);
        vertex.tangent = length > 1e-6f ? t / length : fallbackTangent(vertex.normal);
    }
}

} // namespace shadelab::geometry
