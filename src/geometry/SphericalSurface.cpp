// SPDX-License-Identifier: MIT
#include "geometry/SphericalSurface.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <utility>

#include <glm/geometric.hpp>

#include "geometry/Meshes.h"

namespace shadelab::geometry {
namespace {

// The sphere's mapping of SCENE_FORMAT.md: u = atan2(x, z) / 2pi in [0, 1), v = 1 - acos(y)/pi.
glm::vec2 sphereUv(const glm::vec3& d) {
    double u =
        std::atan2(static_cast<double>(d.x), static_cast<double>(d.z)) / (2.0 * std::numbers::pi);
    if (u < 0.0) {
        u += 1.0;
    }
    const double v =
        1.0 - std::acos(std::clamp(static_cast<double>(d.y), -1.0, 1.0)) / std::numbers::pi;
    return {static_cast<float>(u), static_cast<float>(v)};
}

bool isPole(const glm::vec3& d) {
    return std::abs(d.y) > 1.0f - 1e-6f;
}

} // namespace

IndexedSurface subdividedIcosahedron(int subdivisions) {
    IndexedSurface s;
    // Poles, then an upper ring at 0, 72, ... degrees from +z and a lower ring half a step on:
    // the icosahedron's twelve vertices with two of them on the y axis.
    const double ringY = 1.0 / std::sqrt(5.0), ringRadius = 2.0 / std::sqrt(5.0);
    s.positions.push_back({0.0f, 1.0f, 0.0f});
    s.positions.push_back({0.0f, -1.0f, 0.0f});
    for (int ring = 0; ring < 2; ++ring) {
        for (int k = 0; k < 5; ++k) {
            const double angle = 2.0 * std::numbers::pi * (k + 0.5 * ring) / 5.0;
            s.positions.push_back({static_cast<float>(ringRadius * std::sin(angle)),
                                   static_cast<float>(ring == 0 ? ringY : -ringY),
                                   static_cast<float>(ringRadius * std::cos(angle))});
        }
    }
    auto upper = [](int k) { return static_cast<std::uint32_t>(2 + (k % 5)); };
    auto lower = [](int k) { return static_cast<std::uint32_t>(7 + (k % 5)); };
    for (int k = 0; k < 5; ++k) {
        // The angle grows towards +x from +z, which is to the right seen from outside.
        s.indices.insert(s.indices.end(), {0, upper(k), upper(k + 1)});
        s.indices.insert(s.indices.end(), {upper(k), lower(k), upper(k + 1)});
        s.indices.insert(s.indices.end(), {lower(k), lower(k + 1), upper(k + 1)});
        s.indices.insert(s.indices.end(), {1, lower(k + 1), lower(k)});
    }
    for (int step = 0; step < subdivisions; ++step) {
        std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> midpoints;
        auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
            const auto key = std::minmax(a, b);
            if (auto it = midpoints.find(key); it != midpoints.end()) {
                return it->second;
            }
            const auto index = static_cast<std::uint32_t>(s.positions.size());
            s.positions.push_back(glm::normalize(s.positions[a] + s.positions[b]));
            midpoints.emplace(key, index);
            return index;
        };
        std::vector<std::uint32_t> finer;
        finer.reserve(s.indices.size() * 4);
        for (std::size_t i = 0; i < s.indices.size(); i += 3) {
            const std::uint32_t a = s.indices[i], b = s.indices[i + 1], c = s.indices[i + 2];
            const std::uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
            finer.insert(finer.end(), {a, ab, ca, ab, b, bc, ca, bc, c, ab, bc, ca});
        }
        s.indices = std::move(finer);
    }
    return s;
}

std::vector<glm::vec3> areaWeightedNormals(const IndexedSurface& surface) {
    std::vector<glm::vec3> sums(surface.positions.size(), glm::vec3(0.0f));
    for (std::size_t i = 0; i < surface.indices.size(); i += 3) {
        const std::uint32_t a = surface.indices[i], b = surface.indices[i + 1],
                            c = surface.indices[i + 2];
        // The cross product's length is twice the area: larger triangles weigh more.
        const glm::vec3 face = glm::cross(surface.positions[b] - surface.positions[a],
                                          surface.positions[c] - surface.positions[a]);
        sums[a] += face;
        sums[b] += face;
        sums[c] += face;
    }
    for (glm::vec3& n : sums) {
        n = glm::normalize(n);
    }
    return sums;
}

MeshData withSphericalUvs(const IndexedSurface& sphere, const std::vector<glm::vec3>& positions,
                          const std::vector<glm::vec3>& normals, float vMin, float vMax) {
    MeshData mesh;
    // Key: shared vertex and whether its u was moved past 1 for a triangle across the seam.
    std::map<std::pair<std::uint32_t, bool>, std::uint32_t> made;
    auto emit = [&](std::uint32_t shared, glm::vec2 uv) {
        const auto index = static_cast<std::uint32_t>(mesh.vertices.size());
        Vertex v;
        v.position = positions[shared];
        v.normal = normals[shared];
        v.uv = {uv.x, vMin + (vMax - vMin) * uv.y};
        mesh.vertices.push_back(v);
        return index;
    };
    for (std::size_t i = 0; i < sphere.indices.size(); i += 3) {
        std::array<std::uint32_t, 3> corner{sphere.indices[i], sphere.indices[i + 1],
                                            sphere.indices[i + 2]};
        std::array<glm::vec2, 3> uv{};
        std::array<bool, 3> pole{};
        float lowest = 1.0f, highest = 0.0f;
        for (int k = 0; k < 3; ++k) {
            uv[k] = sphereUv(sphere.positions[corner[k]]);
            pole[k] = isPole(sphere.positions[corner[k]]);
            if (!pole[k]) {
                lowest = std::min(lowest, uv[k].x);
                highest = std::max(highest, uv[k].x);
            }
        }
        // A triangle across the seam would interpolate u backwards over the whole image: move
        // its small u's up by one instead, so it spans a sliver just past u = 1.
        const bool acrossSeam = highest - lowest > 0.5f;
        std::array<bool, 3> moved{};
        float sum = 0.0f;
        int count = 0;
        for (int k = 0; k < 3; ++k) {
            if (!pole[k]) {
                moved[k] = acrossSeam && uv[k].x < 0.5f;
                uv[k].x += moved[k] ? 1.0f : 0.0f;
                sum += uv[k].x;
                ++count;
            }
        }
        std::array<std::uint32_t, 3> out{};
        for (int k = 0; k < 3; ++k) {
            if (pole[k]) {
                // u is undefined at a pole; the triangle's own middle u keeps its texels square.
                out[k] = emit(corner[k], {sum / static_cast<float>(count), uv[k].y});
                continue;
            }
            const auto key = std::make_pair(corner[k], moved[k]);
            if (auto it = made.find(key); it != made.end()) {
                out[k] = it->second;
            } else {
                out[k] = emit(corner[k], uv[k]);
                made.emplace(key, out[k]);
            }
        }
        mesh.indices.insert(mesh.indices.end(), out.begin(), out.end());
    }
    computeTangentsFromUvs(mesh);
    return mesh;
}

} // namespace shadelab::geometry
