// SPDX-License-Identifier: MIT
// The solids of Shapes.h: counts, winding, outward normals, uvs and tangents.

#include <array>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "MeshChecks.h"
#include "geometry/Meshes.h"

namespace shadelab::geometry {
namespace {

using checks::expectNormalsAwayFrom;
using checks::expectTangentsAlongU;
using checks::expectUvsWithin;
using checks::expectWellFormed;
using checks::signedVolume;

// The area of a regular polygon inscribed in the unit circle: the exact cross-section of a
// tessellated cylinder or cone.
double polygonArea(int sides) {
    return 0.5 * sides * std::sin(2.0 * std::numbers::pi / sides);
}

void expectAllWithinUnitCube(const MeshData& mesh) {
    for (const Vertex& v : mesh.vertices) {
        for (int c = 0; c < 3; ++c) {
            ASSERT_LE(std::abs(v.position[c]), 1.0f + 1e-5f);
        }
    }
}

TEST(Cylinder, CountsWindingNormalsAndVolume) {
    const MeshData mesh = makeCylinder();
    EXPECT_EQ(mesh.triangleCount(), 4u * 32u);
    expectWellFormed(mesh);
    expectUvsWithin(mesh);
    expectTangentsAlongU(mesh);
    expectAllWithinUnitCube(mesh);
    // On the side and on both caps, the normal points away from the origin.
    expectNormalsAwayFrom(mesh, [](std::size_t) { return glm::vec3(0.0f); });
    EXPECT_NEAR(signedVolume(mesh), 2.0 * polygonArea(32), 1e-4);
}

TEST(Cylinder, OpenAndCoarse) {
    const MeshData open = makeCylinder({.slices = 5, .capped = false});
    EXPECT_EQ(open.triangleCount(), 2u * 5u);
    expectWellFormed(open);
    for (const Vertex& v : open.vertices) {
        EXPECT_NEAR(v.normal.y, 0.0f, 1e-6f);
        EXPECT_NEAR(std::hypot(v.position.x, v.position.z), 1.0f, 1e-5f);
    }
    EXPECT_THROW(makeCylinder({.slices = 2}), std::invalid_argument);
}

TEST(Cone, CountsWindingNormalsAndVolume) {
    const MeshData mesh = makeCone();
    EXPECT_EQ(mesh.triangleCount(), 2u * 32u);
    expectWellFormed(mesh);
    expectUvsWithin(mesh);
    expectTangentsAlongU(mesh);
    expectAllWithinUnitCube(mesh);
    expectNormalsAwayFrom(mesh, [](std::size_t) { return glm::vec3(0.0f); });
    EXPECT_NEAR(signedVolume(mesh), polygonArea(32) * 2.0 / 3.0, 1e-4);
    // The side's normal leans up by atan(radius / height): (2, 1) / sqrt(5) in (radial, y).
    for (const Vertex& v : mesh.vertices) {
        if (v.normal.y > 0.0f) {
            EXPECT_NEAR(v.normal.y, 1.0f / std::sqrt(5.0f), 1e-5f);
        }
    }
    EXPECT_EQ(makeCone({.slices = 7, .capped = false}).triangleCount(), 7u);
    EXPECT_THROW(makeCone({.slices = 0}), std::invalid_argument);
}

TEST(Torus, CountsWindingNormalsAndVolume) {
    const TorusDesc desc;
    const MeshData mesh = makeTorus();
    EXPECT_EQ(mesh.triangleCount(), 2u * 48u * 24u);
    expectWellFormed(mesh);
    expectUvsWithin(mesh);
    expectTangentsAlongU(mesh);
    expectAllWithinUnitCube(mesh);
    // Outward is away from the nearest point of the tube's centre circle, not from the origin:
    // the inner half faces the hole.
    auto tubeCentre = [&](std::size_t v) {
        const glm::vec3 p = mesh.vertices[v].position;
        return desc.majorRadius * glm::normalize(glm::vec3(p.x, 0.0f, p.z));
    };
    expectNormalsAwayFrom(mesh, tubeCentre);
    for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
        EXPECT_NEAR(glm::length(mesh.vertices[v].position - tubeCentre(v)), desc.minorRadius,
                    1e-5f);
    }
    const double exact = 2.0 * std::numbers::pi * std::numbers::pi * desc.majorRadius *
                         desc.minorRadius * desc.minorRadius;
    EXPECT_NEAR(signedVolume(mesh), exact, 0.02 * exact);
    EXPECT_EQ(makeTorus({.rings = 5, .sides = 3}).triangleCount(), 30u);
    EXPECT_THROW(makeTorus({.majorRadius = 0.2f, .minorRadius = 0.3f}), std::invalid_argument);
}

TEST(Icosphere, CountsWindingNormalsAndUvs) {
    for (int subdivisions : {0, 1, 3}) {
        const MeshData mesh = makeIcosphere({.subdivisions = subdivisions});
        EXPECT_EQ(mesh.triangleCount(), 20u << (2 * subdivisions));
        expectWellFormed(mesh);
        // Triangles across the seam run u a little past 1: by a fifth at most, at the poles.
        expectUvsWithin(mesh, 1.2f + 1e-5f);
        expectTangentsAlongU(mesh);
        expectNormalsAwayFrom(mesh, [](std::size_t) { return glm::vec3(0.0f); });
        for (const Vertex& v : mesh.vertices) {
            EXPECT_NEAR(glm::length(v.position), 1.0f, 1e-5f);
            EXPECT_NEAR(glm::dot(v.normal, v.position), 1.0f, 1e-5f);
            // The sphere's v: 1 - acos(y) / pi (its u is checked by the tangents above).
            EXPECT_NEAR(v.uv.y,
                        1.0f - std::acos(std::clamp(v.position.y, -1.0f, 1.0f)) /
                                   std::numbers::pi_v<float>,
                        1e-5f);
        }
    }
    EXPECT_GT(signedVolume(makeIcosphere()), 0.95 * 4.0 / 3.0 * std::numbers::pi);
    EXPECT_THROW(makeIcosphere({.subdivisions = -1}), std::invalid_argument);
}

TEST(Icosphere, NoTriangleInterpolatesUAcrossTheWholeImage) {
    const MeshData mesh = makeIcosphere({.subdivisions = 2});
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
        std::array<float, 3> u{};
        for (int k = 0; k < 3; ++k) {
            u[static_cast<std::size_t>(k)] = mesh.vertices[mesh.indices[3 * t + k]].uv.x;
        }
        EXPECT_LT(*std::max_element(u.begin(), u.end()) - *std::min_element(u.begin(), u.end()),
                  0.21f)
            << "triangle " << t;
    }
}

} // namespace
} // namespace shadelab::geometry
