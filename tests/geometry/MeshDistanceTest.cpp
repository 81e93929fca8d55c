// SPDX-License-Identifier: MIT
// geometry/MeshDistance.h, the measure level of detail is chosen by: known distances between
// simple meshes, and a cone's coarser tessellation as far off as its base ring's sagitta, which
// the normals' turn towards the apex does not inflate.

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "geometry/MeshDistance.h"
#include "geometry/Meshes.h"
#include "geometry/Shapes.h"

namespace shadelab::geometry {
namespace {

TEST(MeshDistance, AMeshIsNoDistanceFromItself) {
    const MeshData sphere = makeSphere();
    EXPECT_LT(meshDistance(sphere, sphere), 1e-6f);
}

TEST(MeshDistance, APlaneMovedAlongItsNormalIsThatFarAway) {
    const MeshData plane = makePlane();
    MeshData moved = plane;
    for (Vertex& v : moved.vertices) {
        v.position.y += 0.25f;
    }
    EXPECT_NEAR(meshDistance(plane, moved), 0.25f, 1e-5f);
    EXPECT_NEAR(meshDistance(moved, plane), 0.25f, 1e-5f) << "symmetric";
}

TEST(MeshDistance, ACoarserConeIsOffByItsBaseSagitta) {
    // The 16-slice cone's ring is a subset of the 32-slice one's; a fine base vertex between
    // two coarse ones lies the sagitta s = 1 - cos(pi / 16) outside the coarse chord, and the
    // coarse side (slope 2 over 1) is nearer by the radial part of its normal, 2 / sqrt(5).
    const double sagitta = 1.0 - std::cos(std::numbers::pi / 16);
    const float d = meshDistance(makeCone({.slices = 16}), makeCone({.slices = 32}));
    EXPECT_GE(d, 0.99 * sagitta * 2.0 / std::sqrt(5.0));
    EXPECT_LE(d, 1.01 * sagitta);
}

TEST(MeshDistance, PointTriangleDistanceByRegion) {
    const glm::vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
    EXPECT_FLOAT_EQ(pointTriangleDistance({0.2f, 0.2f, 0.5f}, a, b, c), 0.5f) << "above the face";
    EXPECT_FLOAT_EQ(pointTriangleDistance({-3, -4, 0}, a, b, c), 5.0f) << "nearest a corner";
    EXPECT_FLOAT_EQ(pointTriangleDistance({0.5f, -2, 0}, a, b, c), 2.0f) << "nearest an edge";
    EXPECT_FLOAT_EQ(pointTriangleDistance({1, 1, 0}, a, b, c), std::sqrt(0.5f)) << "the long edge";
}

} // namespace
} // namespace shadelab::geometry
