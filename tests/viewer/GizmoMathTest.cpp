// SPDX-License-Identifier: MIT
// The object gizmo's pure geometry (viewer/GizmoMath.h), against values worked by hand.

#include <cmath>

#include <gtest/gtest.h>

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "viewer/GizmoMath.h"

namespace shadelab::viewer::gizmo {
namespace {

TEST(GizmoMath, TheNearestPointOfAnAxisToARayThatCrossesIt) {
    // A ray straight down through (3, 0, 0) crosses the x axis there: s = 3.
    const Ray down{{3.0, 5.0, 0.0}, {0.0, -1.0, 0.0}};
    EXPECT_NEAR(*nearestOnAxis(down, {0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}), 3.0, 1e-12);
    // From an axis through (1, 0, 0), the same point is 2 along.
    EXPECT_NEAR(*nearestOnAxis(down, {1.0, 0.0, 0.0}, {1.0, 0.0, 0.0}), 2.0, 1e-12);
    // A ray that misses the axis by 2 in z still has its nearest point above x = 3.
    const Ray beside{{3.0, 5.0, 2.0}, {0.0, -1.0, 0.0}};
    EXPECT_NEAR(*nearestOnAxis(beside, {0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}), 3.0, 1e-12);
    // Along the axis itself nothing is decided.
    EXPECT_FALSE(nearestOnAxis({{0.0, 0.0, 5.0}, {1.0, 0.0, 0.0}}, {}, {1.0, 0.0, 0.0}));
}

TEST(GizmoMath, ARayMeetsAPlaneInFrontAndNotBehindOrAlongIt) {
    const Ray down{{1.0, 4.0, 2.0}, glm::normalize(glm::dvec3(1.0, -2.0, 0.0))};
    const auto hit = hitPlane(down, {0.0, 0.0, 0.0}, {0.0, 1.0, 0.0});
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->x, 3.0, 1e-12); // 4 down is 2 across
    EXPECT_NEAR(hit->y, 0.0, 1e-12);
    EXPECT_NEAR(hit->z, 2.0, 1e-12);
    EXPECT_FALSE(hitPlane({{0.0, 4.0, 0.0}, {0.0, 1.0, 0.0}}, {}, {0.0, 1.0, 0.0})) << "behind";
    EXPECT_FALSE(hitPlane({{0.0, 4.0, 0.0}, {1.0, 0.0, 0.0}}, {}, {0.0, 1.0, 0.0})) << "along";
}

TEST(GizmoMath, AnglesAboutAnAxisTurnAnticlockwiseSeenFromItsTip) {
    const glm::dvec3 y(0.0, 1.0, 0.0), x(1.0, 0.0, 0.0);
    // Seen from +y, x turns towards -z: the right-hand rule, as glm::angleAxis turns.
    EXPECT_NEAR(angleAbout({0.0, 0.0, -1.0}, {}, y, x), glm::half_pi<double>(), 1e-12);
    EXPECT_NEAR(angleAbout({0.0, 3.0, 1.0}, {}, y, x), -glm::half_pi<double>(), 1e-12)
        << "the height along the axis does not matter";
    const glm::dvec3 turned = glm::dmat3(glm::rotate(glm::dmat4(1.0), 0.7, y)) * x;
    EXPECT_NEAR(angleAbout(turned, {}, y, x), 0.7, 1e-12);
    EXPECT_NEAR(wrapAngle(1.5 * glm::pi<double>()), -0.5 * glm::pi<double>(), 1e-12);
    EXPECT_NEAR(wrapAngle(-glm::pi<double>()), glm::pi<double>(), 1e-12);
    const glm::dvec3 p = perpendicular(glm::normalize(glm::dvec3(1.0, 2.0, 3.0)));
    EXPECT_NEAR(glm::dot(p, glm::normalize(glm::dvec3(1.0, 2.0, 3.0))), 0.0, 1e-12);
    EXPECT_NEAR(glm::length(p), 1.0, 1e-12);
}

TEST(GizmoMath, SnappingGoesToTheNearestStep) {
    EXPECT_DOUBLE_EQ(snap(1.9245, 0.25), 2.0);
    EXPECT_DOUBLE_EQ(snap(-0.13, 0.25), -0.25);
    EXPECT_DOUBLE_EQ(snap(1.34, 0.1), 1.3000000000000003);
    EXPECT_DOUBLE_EQ(snap(0.7, 0.0), 0.7) << "no step, no snap";
}

TEST(GizmoMath, PixelsAndRaysAgree) {
    // four-spheres' camera: 8 above the origin looking down, up -z, fovY 60, 256 x 192.
    const glm::mat4 view = glm::lookAt(glm::vec3(0, 8, 0), glm::vec3(0), glm::vec3(0, 0, -1));
    const glm::mat4 projection =
        glm::perspective(glm::radians(60.0f), 256.0f / 192.0f, 0.1f, 100.f);
    const glm::mat4 vp = projection * view;
    const scene::ImageSize size{256, 192};
    const auto centre = pixelOf(vp, size, {0.0, 0.0, 0.0});
    ASSERT_TRUE(centre);
    EXPECT_NEAR(centre->x, 128.0, 1e-3);
    EXPECT_NEAR(centre->y, 96.0, 1e-3);
    const double perUnit = 192.0 / (2.0 * 8.0 * std::tan(glm::radians(30.0)));
    const auto east = pixelOf(vp, size, {2.0, 0.0, 0.0});
    EXPECT_NEAR(east->x, 128.0 + 2.0 * perUnit, 1e-3);
    // The ray through that pixel comes down onto (2, 0, 0).
    const Ray ray = rayThroughPixel(vp, size, east->x, east->y);
    const auto hit = hitPlane(ray, {0.0, 0.0, 0.0}, {0.0, 1.0, 0.0});
    EXPECT_NEAR(hit->x, 2.0, 1e-4);
    EXPECT_NEAR(hit->z, 0.0, 1e-4);
    EXPECT_FALSE(pixelOf(vp, size, {0.0, 9.0, 0.0})) << "behind the eye";
}

TEST(GizmoMath, DistanceToASegment) {
    EXPECT_DOUBLE_EQ(distanceToSegment({5.0, 3.0}, {0.0, 0.0}, {10.0, 0.0}), 3.0);
    EXPECT_DOUBLE_EQ(distanceToSegment({13.0, 4.0}, {0.0, 0.0}, {10.0, 0.0}), 5.0) << "past b";
    EXPECT_DOUBLE_EQ(distanceToSegment({1.0, 1.0}, {1.0, 1.0}, {1.0, 1.0}), 0.0);
}

} // namespace
} // namespace shadelab::viewer::gizmo
