// SPDX-License-Identifier: MIT
// Angle-weighted smooth normals with a crease angle (see SmoothNormals.h).

#include "geometry/SmoothNormals.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <unordered_map>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

namespace shadelab::geometry {
namespace {

// Positions compared bit for bit: the OBJ loader copies one `v` into every corner that uses it.
struct PositionKey {
    std::array<std::uint32_t, 3> bits;
    bool operator==(const PositionKey&) const = default;
};
struct PositionHash {
    std::size_t operator()(const PositionKey& k) const {
        std::uint64_t h = 0x9E3779B97F4A7C15ull;
        for (std::uint32_t b : k.bits) {
            h = (h ^ b) * 0xBF58476D1CE4E5B9ull;
            h ^= h >> 31;
        }
        return static_cast<std::size_t>(h);
    }
};
PositionKey keyOf(const glm::vec3& p) {
    // +0.0f folds -0.0 into 0.0, which are the same point.
    const glm::vec3 q = p + glm::vec3(0.0f);
    PositionKey key{};
    std::memcpy(key.bits.data(), &q, sizeof q);
    return key;
}

// The angle of triangle corner k (0, 1, 2) between its two edges.
float cornerAngle(const glm::vec3 p[3], int k) {
    const glm::vec3 a = glm::normalize(p[(k + 1) % 3] - p[k]);
    const glm::vec3 b = glm::normalize(p[(k + 2) % 3] - p[k]);
    return std::acos(std::clamp(glm::dot(a, b), -1.0f, 1.0f));
}

} // namespace

void smoothNormals(MeshData& mesh, float creaseDegrees) {
    const std::size_t triangles = mesh.triangleCount();
    std::vector<glm::vec3> faceNormal(triangles);
    std::vector<std::array<float, 3>> angle(triangles);
    // Every corner (triangle * 3 + k) grouped by where it is.
    std::unordered_map<PositionKey, std::vector<std::uint32_t>, PositionHash> around;
    for (std::size_t t = 0; t < triangles; ++t) {
        glm::vec3 p[3];
        for (int k = 0; k < 3; ++k) {
            p[k] = mesh.vertices[mesh.indices[t * 3 + k]].position;
        }
        const glm::vec3 cross = glm::cross(p[1] - p[0], p[2] - p[0]);
        // A triangle without area has no normal and no angles; it then counts for nothing.
        const bool degenerate = glm::length(cross) == 0.0f;
        faceNormal[t] = degenerate ? glm::vec3(0.0f) : glm::normalize(cross);
        for (int k = 0; k < 3; ++k) {
            angle[t][k] = degenerate ? 0.0f : cornerAngle(p, k);
            around[keyOf(p[k])].push_back(static_cast<std::uint32_t>(t * 3 + k));
        }
    }
    // A hair below cos(crease), so that coplanar faces still merge at crease 0.
    const float cosCrease = std::cos(glm::radians(creaseDegrees)) - 1e-6f;

    std::vector<Vertex> vertices;
    std::vector<std::uint32_t> indices(mesh.indices.size());
    // Corners with the same position, uv and normal share one vertex, whether or not the
    // loader gave them one (it gives each face of a file without `vn` its own).
    using Key = std::array<float, 8>;
    std::map<Key, std::uint32_t> made;
    for (std::size_t corner = 0; corner < mesh.indices.size(); ++corner) {
        const std::size_t t = corner / 3;
        const Vertex& old = mesh.vertices[mesh.indices[corner]];
        glm::vec3 sum(0.0f);
        for (std::uint32_t other : around[keyOf(old.position)]) {
            const glm::vec3& n = faceNormal[other / 3];
            if (glm::dot(n, faceNormal[t]) >= cosCrease) {
                sum += angle[other / 3][other % 3] * n;
            }
        }
        Vertex v = old;
        v.normal = glm::length(sum) > 0.0f             ? glm::normalize(sum)
                   : glm::length(faceNormal[t]) > 0.0f ? faceNormal[t]
                                                       : old.normal;
        const Key key{v.position.x, v.position.y, v.position.z, v.uv.x,
                      v.uv.y,       v.normal.x,   v.normal.y,   v.normal.z};
        const auto [it, inserted] = made.emplace(key, static_cast<std::uint32_t>(vertices.size()));
        if (inserted) {
            vertices.push_back(v);
        }
        indices[corner] = it->second;
    }
    mesh.vertices = std::move(vertices);
    mesh.indices = std::move(indices);
}

} // namespace shadelab::geometry
