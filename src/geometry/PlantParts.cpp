// SPDX-License-Identifier: MIT
#include "geometry/PlantParts.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include "geometry/Frustum.h"
#include "geometry/Meshes.h"
#include "geometry/Plants.h"
#include "geometry/SphericalSurface.h"

namespace shadelab::geometry::plants {
namespace {

// Moves v from [0, 1] into the atlas band [low, high]. An affine map with a positive scale
// keeps dP/du, so the tangents computed before stay right.
void intoBand(MeshData& mesh, float low, float high) {
    for (Vertex& v : mesh.vertices) {
        v.uv.y = low + (high - low) * v.uv.y;
    }
}

// A rotation that takes +y to `up` (unit), about the axis perpendicular to both.
glm::mat3 turnUpTo(const glm::vec3& up) {
    const glm::vec3 y(0.0f, 1.0f, 0.0f);
    const glm::vec3 axis = glm::cross(y, up);
    const float s = glm::length(axis), c = glm::dot(y, up);
    if (s < 1e-6f) {
        return glm::mat3(1.0f); // (stems never point down)
    }
    const glm::vec3 k = axis / s;
    const glm::mat3 cross(0.0f, k.z, -k.y, -k.z, 0.0f, k.x, k.y, -k.x, 0.0f); // columns
    return glm::mat3(1.0f) + s * cross + (1.0f - c) * cross * cross;          // Rodrigues
}

// One card centred at p, facing n (unit), turned by `spin` about n; u along its width.
void appendCard(MeshData& mesh, const glm::vec3& p, const glm::vec3& n, float spin,
                float halfWidth) {
    glm::vec3 t = glm::cross(glm::vec3(0.0f, 1.0f, 0.0f), n);
    t = glm::dot(t, t) < 1e-6f ? glm::vec3(1.0f, 0.0f, 0.0f) : glm::normalize(t);
    t = t * std::cos(spin) + glm::cross(n, t) * std::sin(spin);
    const glm::vec3 b = glm::cross(n, t); // (t, b, n) right-handed: counter-clockwise from n
    // The canopy band is 6/16 of the atlas high and all of it wide: the card keeps its aspect.
    const float halfHeight = 0.75f * halfWidth;
    const auto first = static_cast<std::uint32_t>(mesh.vertices.size());
    const float corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (const auto& c : corners) {
        mesh.vertices.push_back({p + t * (c[0] * halfWidth) + b * (c[1] * halfHeight),
                                 n,
                                 t,
                                 {0.5f + 0.5f * c[0], c[1] < 0 ? canopyVMin : canopyVMax}});
    }
    for (const std::uint32_t k : {0u, 1u, 2u, 0u, 2u, 3u}) {
        mesh.indices.push_back(first + k);
    }
}

// A unit direction, tilted away from `d` by up to about 30 degrees at random.
glm::vec3 tilted(Random& random, const glm::vec3& d) {
    const glm::vec3 wobble(random.between(-0.5, 0.5), random.between(-0.5, 0.5),
                           random.between(-0.5, 0.5));
    const glm::vec3 n = d + wobble;
    return glm::dot(n, n) < 1e-6f ? d : glm::normalize(n);
}

} // namespace

MeshData leafCards(Random& random, const glm::vec3& centre, const glm::vec3& radii, int count) {
    MeshData part;
    const float halfWidth = 0.2f * (radii.x + radii.y + radii.z) / 3.0f;
    for (int k = 0; k < count; ++k) {
        // More cards on the upper half, where a crown's leaves catch the light.
        const float z = random.between(-0.6, 1.0);
        const float angle = random.between(0.0, 2.0 * std::numbers::pi);
        const float ring = std::sqrt(std::max(0.0f, 1.0f - z * z));
        const glm::vec3 d(ring * std::cos(angle), z, ring * std::sin(angle));
        const glm::vec3 p = centre + radii * d * random.between(0.7, 1.0);
        const glm::vec3 n = tilted(random, d);
        appendCard(part, p, n, random.between(0.0, 2.0 * std::numbers::pi), halfWidth);
    }
    return part;
}

MeshData coneCards(Random& random, float baseY, float height, float radius, int count) {
    MeshData part;
    const float slope = radius / height;
    for (int k = 0; k < count; ++k) {
        const float h = random.between(0.0, 0.85);
        const float angle = random.between(0.0, 2.0 * std::numbers::pi);
        const glm::vec3 out(std::cos(angle), 0.0f, std::sin(angle));
        const glm::vec3 p = out * (radius * (1.0f - h)) + glm::vec3(0.0f, baseY + h * height, 0.0f);
        const glm::vec3 d = glm::normalize(out + glm::vec3(0.0f, slope, 0.0f));
        appendCard(part, p, tilted(random, d), random.between(0.0, 2.0 * std::numbers::pi),
                   0.16f * radius + 0.05f);
    }
    return part;
}

MeshData stem(const glm::vec3& base, const glm::vec3& up, float height, float bottomRadius,
              float topRadius, int slices) {
    MeshData part = makeFrustum({.slices = slices,
                                 .bottomY = 0.0f,
                                 .topY = height,
                                 .bottomRadius = bottomRadius,
                                 .topRadius = topRadius,
                                 .capBottom = true,
                                 .capTop = true});
    intoBand(part, trunkVMin, trunkVMax);
    // A rotation carries normals and tangents as it carries positions.
    const glm::mat3 turn = turnUpTo(up);
    for (Vertex& v : part.vertices) {
        v.position = base + turn * v.position;
        v.normal = glm::normalize(turn * v.normal);
        v.tangent = glm::normalize(turn * v.tangent);
    }
    return part;
}

MeshData crown(Random& random, const glm::vec3& centre, const glm::vec3& radii, int subdivisions) {
    const IndexedSurface sphere = subdividedIcosahedron(subdivisions);
    // The bulge: three random waves over the direction, together at most +-16% of the radius,
    // so the surface stays star-shaped and every slope stays gentle.
    struct Wave {
        glm::vec3 direction;
        float frequency, phase, amplitude;
    };
    std::array<Wave, 3> waves{};
    for (Wave& w : waves) {
        const float z = random.between(-1.0, 1.0);
        const float angle = random.between(0.0, 2.0 * std::numbers::pi);
        const float r = std::sqrt(1.0f - z * z);
        w = {{r * std::cos(angle), z, r * std::sin(angle)},
             random.between(2.0, 4.0),
             random.between(0.0, 2.0 * std::numbers::pi),
             random.between(0.03, 0.055)};
    }
    IndexedSurface lumpy = sphere;
    for (glm::vec3& p : lumpy.positions) {
        float bulge = 1.0f;
        for (const Wave& w : waves) {
            bulge += w.amplitude * std::sin(w.frequency * glm::dot(p, w.direction) + w.phase);
        }
        p = centre + radii * (bulge * p);
    }
    MeshData part = withSphericalUvs(sphere, lumpy.positions, areaWeightedNormals(lumpy),
                                     canopyVMin, canopyVMax);
    return part;
}

MeshData tier(float baseY, float height, float radius, int slices) {
    MeshData part = makeFrustum({.slices = slices,
                                 .bottomY = baseY,
                                 .topY = baseY + height,
                                 .bottomRadius = radius,
                                 .topRadius = 0.0f,
                                 .capBottom = true,
                                 .capTop = false});
    intoBand(part, canopyVMin, canopyVMax);
    return part;
}

void append(MeshData& mesh, const MeshData& part) {
    const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
    mesh.vertices.insert(mesh.vertices.end(), part.vertices.begin(), part.vertices.end());
    for (std::uint32_t i : part.indices) {
        mesh.indices.push_back(base + i);
    }
}

void standInUnitCube(MeshData& mesh) {
    float bottom = mesh.vertices.front().position.y, top = bottom, reach = 0.0f;
    for (const Vertex& v : mesh.vertices) {
        bottom = std::min(bottom, v.position.y);
        top = std::max(top, v.position.y);
        reach = std::max({reach, std::abs(v.position.x), std::abs(v.position.z)});
    }
    // Uniform, so normals and tangents are unchanged.
    const float scale = std::min(2.0f / (top - bottom), 1.0f / reach);
    for (Vertex& v : mesh.vertices) {
        v.position = glm::vec3(v.position.x, v.position.y - bottom, v.position.z) * scale;
        v.position.y -= 1.0f;
    }
}

} // namespace shadelab::geometry::plants
