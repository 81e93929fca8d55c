// SPDX-License-Identifier: MIT
#include "render/ViewFrustum.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace shadelab::render {

BoundingSphere boundingSphere(const geometry::MeshData& mesh) {
    if (mesh.vertices.empty()) {
        return {};
    }
    glm::vec3 low = mesh.vertices.front().position, high = low;
    for (const geometry::Vertex& v : mesh.vertices) {
        low = glm::min(low, v.position);
        high = glm::max(high, v.position);
    }
    const glm::vec3 centre = 0.5f * (low + high);
    float radius2 = 0.0f;
    for (const geometry::Vertex& v : mesh.vertices) {
        const glm::vec3 d = v.position - centre;
        radius2 = std::max(radius2, glm::dot(d, d));
    }
    return {centre, std::sqrt(radius2)};
}

BoundingSphere transformSphere(const BoundingSphere& local, const glm::mat4& model) {
    const float scale =
        std::max({glm::length(glm::vec3(model[0])), glm::length(glm::vec3(model[1])),
                  glm::length(glm::vec3(model[2]))});
    return {glm::vec3(model * glm::vec4(local.centre, 1.0f)), local.radius * scale};
}

ViewFrustum::ViewFrustum(const glm::mat4& m) {
    // glm is column-major: m[c][r]. Row r of the matrix is (m[0][r], m[1][r], m[2][r], m[3][r]).
    const auto row = [&m](int r) { return glm::vec4(m[0][r], m[1][r], m[2][r], m[3][r]); };
    const glm::vec4 x = row(0), y = row(1), z = row(2), w = row(3);
    planes_ = {w + x, w - x, w + y, w - y, w + z, w - z}; // left, right, bottom, top, near, far
    for (glm::vec4& p : planes_) {
        p /= glm::length(glm::vec3(p));
    }
}

bool ViewFrustum::intersects(const BoundingSphere& s) const {
    return std::all_of(planes_.begin(), planes_.end(), [&s](const glm::vec4& p) {
        return glm::dot(glm::vec3(p), s.centre) + p.w >= -s.radius;
    });
}

} // namespace shadelab::render
