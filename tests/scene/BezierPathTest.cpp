// SPDX-License-Identifier: MIT
// The Bezier path's maths and the `bezier` step: end points, continuity at the joints, the
// tangent, loop against clamp, and align's rotation.

#include <cmath>
#include <stdexcept>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <gtest/gtest.h>

#include "scene/BezierPath.h"
#include "scene/Transform.h"

namespace shadelab::scene {
namespace {

// Two segments with an uneven joint (not C1), so continuity is a real property of the code.
BezierPath twoSegments(bool loop = true) {
    return BezierPath(
        {{0, 0, 0}, {1, 2, 0}, {2, 2, 1}, {3, 0, 1}, {5, -1, 0}, {6, 3, 2}, {7, 0, 4}}, 10.0, loop);
}

void expectNear(const glm::dvec3& a, const glm::dvec3& b, double tolerance = 1e-12) {
    EXPECT_NEAR(a.x, b.x, tolerance);
    EXPECT_NEAR(a.y, b.y, tolerance);
    EXPECT_NEAR(a.z, b.z, tolerance);
}

TEST(BezierPath, PassesThroughItsEndPointsAndJoints) {
    const BezierPath path = twoSegments();
    EXPECT_EQ(path.segmentCount(), 2u);
    expectNear(path.position(0.0), {0, 0, 0});
    expectNear(path.position(0.5), {3, 0, 1}); // the joint is P3
    expectNear(path.position(1.0), {7, 0, 4});
}

TEST(BezierPath, MatchesTheBernsteinFormula) {
    const BezierPath path({{0, 0, 0}, {1, 3, 0}, {3, 3, 0}, {4, 0, 2}}, 1.0, false);
    const double u = 0.3, v = 0.7;
    const glm::dvec3 expected = 3 * v * v * u * glm::dvec3(1, 3, 0) +
                                3 * v * u * u * glm::dvec3(3, 3, 0) +
                                u * u * u * glm::dvec3(4, 0, 2);
    expectNear(path.position(0.3), expected);
}

TEST(BezierPath, IsContinuousAtTheJoints) {
    const BezierPath path = twoSegments();
    for (double e : {1e-6, 1e-9}) {
        // The gap shrinks with e: the curve does not jump at the joint.
        expectNear(path.position(0.5 - e), path.position(0.5 + e), 100.0 * e);
    }
}

TEST(BezierPath, DerivativeMatchesAFiniteDifference) {
    const BezierPath path = twoSegments();
    const double h = 1e-6;
    for (double s : {0.1, 0.3, 0.49, 0.51, 0.8, 0.95}) {
        const glm::dvec3 numeric = (path.position(s + h) - path.position(s - h)) / (2 * h);
        expectNear(path.derivative(s), numeric, 1e-5);
    }
    // At the start, dP/ds = n * 3 (P1 - P0).
    expectNear(path.derivative(0.0), 2.0 * 3.0 * glm::dvec3(1, 2, 0));
}

TEST(BezierPath, LoopsOrClampsOverTime) {
    const BezierPath looped = twoSegments(true), clamped = twoSegments(false);
    EXPECT_DOUBLE_EQ(looped.parameterAt(2.5), 0.25);
    EXPECT_DOUBLE_EQ(looped.parameterAt(12.5), 0.25);
    EXPECT_DOUBLE_EQ(looped.parameterAt(-2.5), 0.75);
    EXPECT_DOUBLE_EQ(looped.parameterAt(10.0), 0.0); // a loop starts over
    EXPECT_DOUBLE_EQ(clamped.parameterAt(2.5), 0.25);
    EXPECT_DOUBLE_EQ(clamped.parameterAt(12.5), 1.0);
    EXPECT_DOUBLE_EQ(clamped.parameterAt(-2.5), 0.0);
    EXPECT_DOUBLE_EQ(clamped.parameterAt(10.0), 1.0); // and a clamped one stays at its end
}

TEST(BezierPath, RefusesABadPointCountOrPeriod) {
    EXPECT_THROW(BezierPath({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, 1.0, true), std::invalid_argument);
    EXPECT_THROW(BezierPath({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {4, 0, 0}}, 1.0, true),
                 std::invalid_argument);
    EXPECT_THROW(BezierPath({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}}, 0.0, true),
                 std::invalid_argument);
    EXPECT_THROW(BezierPath({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}}, -1.0, false),
                 std::invalid_argument);
}

void expectRotationWithZ(const glm::dmat3& m, const glm::dvec3& z) {
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) {
            EXPECT_NEAR(glm::dot(m[i], m[j]), i == j ? 1.0 : 0.0, 1e-12);
        }
    }
    EXPECT_NEAR(glm::determinant(m), 1.0, 1e-12);
    expectNear(m[2], glm::normalize(z), 1e-12);
}

TEST(BezierPath, AlignTurnsZAlongTheTangentAndKeepsYUp) {
    const BezierPath path = twoSegments();
    for (double s : {0.0, 0.2, 0.5, 0.7, 1.0}) {
        const glm::dmat3 frame = path.frame(s);
        expectRotationWithZ(frame, path.derivative(s));
        // y is world +y made perpendicular to the tangent: no sideways lean.
        EXPECT_NEAR(frame[0].y, 0.0, 1e-12);
        EXPECT_GT(frame[1].y, 0.0);
    }
}

TEST(BezierPath, AVerticalTangentAndAStandstillHaveDefinedFrames) {
    const BezierPath up({{0, 0, 0}, {0, 1, 0}, {0, 2, 0}, {0, 3, 0}}, 1.0, true);
    const glm::dmat3 frame = up.frame(0.5);
    expectRotationWithZ(frame, {0, 1, 0});
    expectNear(frame[0], {1, 0, 0});
    // P1 = P0: the derivative vanishes at the start; the frame follows the curve beside it.
    const BezierPath still({{0, 0, 0}, {0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, 1.0, true);
    EXPECT_LT(glm::length(still.derivative(0.0)), 1e-12);
    expectRotationWithZ(still.frame(0.0), {1, 0, 0});
    const BezierPath point({{1, 1, 1}, {1, 1, 1}, {1, 1, 1}, {1, 1, 1}}, 1.0, true);
    EXPECT_EQ(point.frame(0.3), glm::dmat3(1.0));
}

TEST(FollowBezier, TranslatesAndOptionallyAligns) {
    const FollowBezier plain(twoSegments(), false), aligned(twoSegments(), true);
    EXPECT_TRUE(plain.isDynamic());
    const glm::mat4 m = plain.matrix(5.0); // s = 0.5, the joint
    EXPECT_EQ(glm::mat3(m), glm::mat3(1.0f));
    EXPECT_NEAR(m[3].x, 3.0f, 1e-6f);
    EXPECT_NEAR(m[3].z, 1.0f, 1e-6f);
    const glm::mat4 a = aligned.matrix(2.0); // s = 0.2
    const glm::dvec3 tangent = glm::normalize(twoSegments().derivative(0.2));
    EXPECT_NEAR(glm::dot(glm::dvec3(glm::vec3(a * glm::vec4(0, 0, 1, 0))), tangent), 1.0, 1e-6);
    expectNear(glm::dvec3(glm::vec3(a[3])), twoSegments().position(0.2), 1e-6);
    // A copy through the Composite keeps the path.
    Transform t;
    t.add(aligned.clone());
    EXPECT_TRUE(t.isDynamic());
    EXPECT_EQ(t.matrix(2.0), a);
}

} // namespace
} // namespace shadelab::scene
