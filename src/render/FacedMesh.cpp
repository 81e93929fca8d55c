// SPDX-License-Identifier: MIT
#include "render/FacedMesh.h"

#include <glm/geometric.hpp>

namespace shadelab::render {

std::vector<FacedVertex> facedVertices(const geometry::MeshData& mesh) {
    std::vector<FacedVertex> out;
    out.reserve(mesh.indices.size());
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const geometry::Vertex* v[3] = {&mesh.vertices[mesh.indices[t]],
                                        &mesh.vertices[mesh.indices[t + 1]],
                                        &mesh.vertices[mesh.indices[t + 2]]};
        // As flat.geom and the reference do it, but before the model matrix: the normal
        // matrix then carries the normal to world space, as it does every vertex normal.
        glm::vec3 face =
            glm::cross(v[1]->position - v[0]->position, v[2]->position - v[0]->position);
        const float length = glm::length(face);
        face = length > 0.0f ? face / length : v[0]->normal;
        if (glm::dot(face, v[0]->normal + v[1]->normal + v[2]->normal) < 0.0f) {
            face = -face;
        }
        const glm::vec3 centre = (v[0]->position + v[1]->position + v[2]->position) / 3.0f;
        const glm::vec3 tangent = (v[0]->tangent + v[1]->tangent + v[2]->tangent) / 3.0f;
        for (const geometry::Vertex* corner : v) {
            out.push_back({{corner->position, face, tangent, corner->uv}, centre});
        }
    }
    return out;
}

} // namespace shadelab::render
