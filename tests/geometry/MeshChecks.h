// SPDX-License-Identifier: MIT
#pragma once
// Checks that every procedural mesh must pass, shared by the mesh tests. Each reports the first
// few offending triangles or vertices by number rather than flooding the log.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <numeric>
#include <tuple>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "geometry/MeshData.h"

namespace shadelab::geometry::checks {

inline bool finite(const glm::vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

inline glm::vec3 faceNormal(const MeshData& mesh, std::size_t triangle) {
    const glm::vec3 a = mesh.vertices[mesh.indices[3 * triangle]].position;
    const glm::vec3 b = mesh.vertices[mesh.indices[3 * triangle + 1]].position;
    const glm::vec3 c = mesh.vertices[mesh.indices[3 * triangle + 2]].position;
    return glm::cross(b - a, c - a);
}

// Indices in range, no NaN, unit orthogonal frames, triangles with area, and each triangle's
// winding (counter-clockwise from outside) agreeing with its vertex normals.
inline void expectWellFormed(const MeshData& mesh, float minDoubleArea = 1e-10f) {
    ASSERT_EQ(mesh.indices.size() % 3, 0u);
    ASSERT_FALSE(mesh.indices.empty());
    for (std::uint32_t i : mesh.indices) {
        ASSERT_LT(i, mesh.vertices.size());
    }
    int reported = 0;
    for (std::size_t v = 0; v < mesh.vertices.size() && reported < 5; ++v) {
        const Vertex& x = mesh.vertices[v];
        const bool ok = finite(x.position) && finite(x.normal) && finite(x.tangent) &&
                        std::isfinite(x.uv.x) && std::isfinite(x.uv.y) &&
                        std::abs(glm::length(x.normal) - 1.0f) < 1e-4f &&
                        std::abs(glm::length(x.tangent) - 1.0f) < 1e-4f &&
                        std::abs(glm::dot(x.normal, x.tangent)) < 1e-4f;
        if (!ok) {
            ++reported;
            ADD_FAILURE() << "vertex " << v << ": normal (" << x.normal.x << ", " << x.normal.y
                          << ", " << x.normal.z << "), tangent (" << x.tangent.x << ", "
                          << x.tangent.y << ", " << x.tangent.z << ")";
        }
    }
    reported = 0;
    for (std::size_t t = 0; t < mesh.triangleCount() && reported < 5; ++t) {
        const glm::vec3 face = faceNormal(mesh, t);
        const glm::vec3 normals = mesh.vertices[mesh.indices[3 * t]].normal +
                                  mesh.vertices[mesh.indices[3 * t + 1]].normal +
                                  mesh.vertices[mesh.indices[3 * t + 2]].normal;
        if (!(glm::length(face) > minDoubleArea) || !(glm::dot(face, normals) > 0.0f)) {
            ++reported;
            ADD_FAILURE() << "triangle " << t << ": twice its area is " << glm::length(face)
                          << ", its winding against its vertex normals " << glm::dot(face, normals);
        }
    }
}

inline void expectUvsWithin(const MeshData& mesh, float uMax = 1.0f) {
    for (const Vertex& v : mesh.vertices) {
        ASSERT_GE(v.uv.x, 0.0f);
        ASSERT_LE(v.uv.x, uMax);
        ASSERT_GE(v.uv.y, 0.0f);
        ASSERT_LE(v.uv.y, 1.0f);
    }
}

// Tangents come from the uvs: each points along the dP/du of the triangles that use it.
inline void expectTangentsAlongU(const MeshData& mesh) {
    int reported = 0;
    for (std::size_t t = 0; t < mesh.triangleCount() && reported < 5; ++t) {
        const Vertex& a = mesh.vertices[mesh.indices[3 * t]];
        const Vertex& b = mesh.vertices[mesh.indices[3 * t + 1]];
        const Vertex& c = mesh.vertices[mesh.indices[3 * t + 2]];
        const glm::vec2 d1 = b.uv - a.uv, d2 = c.uv - a.uv;
        const float det = d1.x * d2.y - d2.x * d1.y;
        if (std::abs(det) < 1e-9f) {
            continue;
        }
        const glm::vec3 dPdu =
            ((b.position - a.position) * d2.y - (c.position - a.position) * d1.y) / det;
        for (const Vertex* v : {&a, &b, &c}) {
            if (!(glm::dot(v->tangent, dPdu) > 0.0f)) {
                ++reported;
                ADD_FAILURE() << "triangle " << t << ": a tangent points against dP/du";
                break;
            }
        }
    }
}

// The enclosed volume by the divergence theorem: positive when the winding is outward.
inline double signedVolume(const MeshData& mesh) {
    double volume = 0.0;
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
        const glm::dvec3 a = mesh.vertices[mesh.indices[3 * t]].position;
        const glm::dvec3 b = mesh.vertices[mesh.indices[3 * t + 1]].position;
        const glm::dvec3 c = mesh.vertices[mesh.indices[3 * t + 2]].position;
        volume += glm::dot(a, glm::cross(b, c)) / 6.0;
    }
    return volume;
}

// Every vertex normal points away from `inside(vertex)`, a point inside the solid near the
// vertex with that number.
inline void expectNormalsAwayFrom(const MeshData& mesh,
                                  const std::function<glm::vec3(std::size_t)>& inside) {
    int reported = 0;
    for (std::size_t v = 0; v < mesh.vertices.size() && reported < 5; ++v) {
        const Vertex& x = mesh.vertices[v];
        if (!(glm::dot(x.normal, x.position - inside(v)) > 0.0f)) {
            ++reported;
            ADD_FAILURE() << "vertex " << v << " at (" << x.position.x << ", " << x.position.y
                          << ", " << x.position.z << ") has an inward normal";
        }
    }
}

// For meshes made of convex-ish parts (a plant's trunk and crowns): the parts are the sets of
// triangles connected through shared vertices or coincident positions; each vertex normal must
// point away from its part's area-weighted centroid.
inline void expectNormalsAwayFromPartCentroids(const MeshData& mesh) {
    std::vector<std::uint32_t> parent(mesh.vertices.size());
    std::iota(parent.begin(), parent.end(), 0u);
    std::function<std::uint32_t(std::uint32_t)> find = [&](std::uint32_t x) {
        while (parent[x] != x) {
            x = parent[x] = parent[parent[x]];
        }
        return x;
    };
    auto unite = [&](std::uint32_t a, std::uint32_t b) { parent[find(a)] = find(b); };
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
        unite(mesh.indices[3 * t], mesh.indices[3 * t + 1]);
        unite(mesh.indices[3 * t], mesh.indices[3 * t + 2]);
    }
    // Coincident positions (seams, cap rims) join their parts too.
    std::vector<std::uint32_t> order(mesh.vertices.size());
    std::iota(order.begin(), order.end(), 0u);
    auto less = [&](std::uint32_t a, std::uint32_t b) {
        const glm::vec3 p = mesh.vertices[a].position, q = mesh.vertices[b].position;
        return std::tie(p.x, p.y, p.z) < std::tie(q.x, q.y, q.z);
    };
    std::sort(order.begin(), order.end(), less);
    for (std::size_t i = 1; i < order.size(); ++i) {
        if (mesh.vertices[order[i]].position == mesh.vertices[order[i - 1]].position) {
            unite(order[i], order[i - 1]);
        }
    }
    std::vector<glm::dvec3> weighted(mesh.vertices.size(), glm::dvec3(0.0));
    std::vector<double> area(mesh.vertices.size(), 0.0);
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
        const glm::dvec3 a = mesh.vertices[mesh.indices[3 * t]].position;
        const glm::dvec3 b = mesh.vertices[mesh.indices[3 * t + 1]].position;
        const glm::dvec3 c = mesh.vertices[mesh.indices[3 * t + 2]].position;
        const double w = glm::length(glm::cross(b - a, c - a));
        const std::uint32_t root = find(mesh.indices[3 * t]);
        weighted[root] += w * (a + b + c) / 3.0;
        area[root] += w;
    }
    expectNormalsAwayFrom(mesh, [&](std::size_t v) {
        const std::uint32_t root = find(static_cast<std::uint32_t>(v));
        return glm::vec3(weighted[root] / area[root]);
    });
}

} // namespace shadelab::geometry::checks
