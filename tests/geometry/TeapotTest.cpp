// SPDX-License-Identifier: MIT
// The Utah teapot: its count, its shape, no NaN at the points where patches close, and every
// patch wound outwards (the test that catches a patch mirrored without reversing its rows).

#include <cmath>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "MeshChecks.h"
#include "geometry/Meshes.h"

namespace shadelab::geometry {
namespace {

// Moller-Trumbore: does the ray from `origin` along `direction` cross the triangle, ahead?
bool crosses(const glm::dvec3& origin, const glm::dvec3& direction, const glm::dvec3& a,
             const glm::dvec3& b, const glm::dvec3& c) {
    const glm::dvec3 e1 = b - a, e2 = c - a, p = glm::cross(direction, e2);
    const double det = glm::dot(e1, p);
    if (std::abs(det) < 1e-14) {
        return false;
    }
    const glm::dvec3 s = origin - a;
    const double u = glm::dot(s, p) / det;
    const glm::dvec3 q = glm::cross(s, e1);
    const double v = glm::dot(direction, q) / det;
    return u >= 0.0 && v >= 0.0 && u + v <= 1.0 && glm::dot(e2, q) / det > 0.0;
}

TEST(Teapot, TriangleCountFollowsTheFormula) {
    for (int n : {2, 3, 8}) {
        const auto expected = static_cast<std::size_t>(64 * n * n - 8 * n);
        EXPECT_EQ(makeTeapot({.tessellation = n}).triangleCount(), expected) << "n = " << n;
    }
    EXPECT_THROW(makeTeapot({.tessellation = 1}), std::invalid_argument);
}

TEST(Teapot, WellFormedWithoutNaNWhereThePatchesClose) {
    const MeshData mesh = makeTeapot();
    checks::expectWellFormed(mesh, 1e-9f);
    checks::expectUvsWithin(mesh);
    checks::expectTangentsAlongU(mesh);
    EXPECT_GT(checks::signedVolume(mesh), 0.0);
    // The knob's top faces up and the bottom's centre down, although dP/du vanishes at both.
    const Vertex* top = &mesh.vertices.front();
    const Vertex* bottom = top;
    for (const Vertex& v : mesh.vertices) {
        top = v.position.y > top->position.y ? &v : top;
        bottom = v.position.y < bottom->position.y ? &v : bottom;
    }
    EXPECT_GT(top->normal.y, 0.999f);
    EXPECT_LT(bottom->normal.y, -0.999f);
}

TEST(Teapot, FitsTheUnitCubeWithTheSpoutAtPlusX) {
    const MeshData mesh = makeTeapot();
    glm::vec3 low(1e9f), high(-1e9f), spout(0.0f);
    for (const Vertex& v : mesh.vertices) {
        low = glm::min(low, v.position);
        high = glm::max(high, v.position);
        spout = v.position.x > spout.x ? v.position : spout;
    }
    for (int c = 0; c < 3; ++c) {
        EXPECT_GE(low[c], -1.0f);
        EXPECT_LE(high[c], 1.0f);
    }
    EXPECT_GT(high.x - low.x, 1.8f);    // the longest side nearly spans the cube
    EXPECT_NEAR(high.z, -low.z, 1e-4f); // symmetric front to back
    EXPECT_GT(spout.y, 0.0f);           // the spout's tip is high, the handle's side is -x
}

// A ray that leaves a closed surface outwards crosses it an even number of times. The teapot
// is not quite closed and its handle and spout pierce the body, so a few triangles near those
// joints fail; a patch wound inwards fails nearly all of its triangles.
TEST(Teapot, EveryPatchFacesOutwards) {
    const int n = 5;
    const MeshData mesh = makeTeapot({.tessellation = n});
    const std::size_t verticesPerPatch = static_cast<std::size_t>((n + 1) * (n + 1));
    std::vector<int> inward(32, 0), total(32, 0);
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
        const glm::dvec3 a = mesh.vertices[mesh.indices[3 * t]].position;
        const glm::dvec3 b = mesh.vertices[mesh.indices[3 * t + 1]].position;
        const glm::dvec3 c = mesh.vertices[mesh.indices[3 * t + 2]].position;
        const glm::dvec3 normal = glm::normalize(glm::cross(b - a, c - a));
        // Slightly skewed, so the ray never runs exactly along the mirror planes' seams.
        const glm::dvec3 direction = glm::normalize(normal + glm::dvec3(1e-3, 2e-3, 3e-3));
        const glm::dvec3 origin = (a + b + c) / 3.0 + 1e-5 * normal;
        int crossings = 0;
        for (std::size_t o = 0; o < mesh.triangleCount(); ++o) {
            if (o != t && crosses(origin, direction, mesh.vertices[mesh.indices[3 * o]].position,
                                  mesh.vertices[mesh.indices[3 * o + 1]].position,
                                  mesh.vertices[mesh.indices[3 * o + 2]].position)) {
                ++crossings;
            }
        }
        const std::size_t patch = mesh.indices[3 * t] / verticesPerPatch;
        ++total[patch];
        inward[patch] += crossings % 2;
    }
    int allInward = 0, allTotal = 0;
    for (std::size_t p = 0; p < 32; ++p) {
        EXPECT_LT(inward[p] * 2, total[p]) << "patch " << p << ": " << inward[p] << " of "
                                           << total[p] << " triangles face inwards";
        allInward += inward[p];
        allTotal += total[p];
    }
    EXPECT_LT(allInward * 20, allTotal) << allInward << " of " << allTotal;
}

} // namespace
} // namespace shadelab::geometry
