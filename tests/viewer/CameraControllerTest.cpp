// SPDX-License-Identifier: MIT
// The camera controller's maths, without a window: moves, the sphere of directions, zoom,
// and that a still camera notifies nobody.

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "viewer/CameraController.h"

namespace shadelab::viewer {
namespace {

// four-spheres' camera: straight down, with -z as up.
const scene::CameraDesc topDown{.eye = {0, 8, 0}, .target = {0, 0, 0}, .up = {0, 0, -1}};

void expectNear(const glm::vec3& a, const glm::vec3& b, float tolerance = 1e-5f) {
    EXPECT_NEAR(a.x, b.x, tolerance);
    EXPECT_NEAR(a.y, b.y, tolerance);
    EXPECT_NEAR(a.z, b.z, tolerance);
}

TEST(CameraController, StartsLookingWhereTheSceneLooks) {
    CameraController c(topDown);
    expectNear(c.direction(), {0, -1, 0});
    expectNear(c.right(), {1, 0, 0}); // the picture's right is +x, as lookAt makes it
    EXPECT_FLOAT_EQ(c.yawDegrees(), 0.0f);
    EXPECT_FLOAT_EQ(c.pitchDegrees(), 0.0f);
}

TEST(CameraController, EachMoveKeyMovesSpeedTimesDt) {
    scene::Camera camera(topDown);
    CameraController c(topDown, {.speed = 3.0f});
    const double dt = 1.0 / 60.0;
    c.setHeld(Move::Forward, true);
    for (int i = 0; i < 30; ++i) {
        c.update(dt, camera);
    }
    expectNear(camera.desc().eye, {0, 8 - 3.0f * 30 * dt, 0}, 1e-4f);
    c.releaseAll();
    c.setHeld(Move::Right, true);
    c.update(0.5, camera);
    expectNear(camera.desc().eye, {1.5f, 8 - 1.5f, 0}, 1e-4f);
    c.releaseAll();
    c.setHeld(Move::Up, true); // E: along the camera's up, here -z
    c.update(1.0, camera);
    expectNear(camera.desc().eye, {1.5f, 6.5f, -3.0f}, 1e-4f);
    expectNear(camera.desc().target - camera.desc().eye, c.direction());
}

TEST(CameraController, DraggingTurnsOnTheSphereOfDirections) {
    CameraController c(topDown, {.degreesPerPixel = 0.5f});
    c.drag(180.0, 0.0); // 90 degrees to the right
    EXPECT_FLOAT_EQ(c.yawDegrees(), 90.0f);
    expectNear(c.direction(), {1, 0, 0});
    c.drag(0.0, -60.0); // mouse up: look up (towards the camera's up, -z) by 30 degrees
    EXPECT_FLOAT_EQ(c.pitchDegrees(), 30.0f);
    EXPECT_NEAR(glm::length(c.direction()), 1.0f, 1e-6f);
    EXPECT_NEAR(c.direction().z, -0.5f, 1e-5f);
    c.drag(0.0, -1000.0);
    EXPECT_FLOAT_EQ(c.pitchDegrees(), 89.0f) << "pitch stops short of the pole";
}

TEST(CameraController, ScrollZoomsWithinLimits) {
    scene::Camera camera(topDown);
    CameraController c(topDown);
    c.scroll(5.0);
    c.update(0.0, camera);
    EXPECT_FLOAT_EQ(camera.desc().fovYDegrees, 50.0f);
    c.scroll(1000.0);
    EXPECT_FLOAT_EQ(c.fovYDegrees(), 5.0f);
    c.scroll(-1000.0);
    EXPECT_FLOAT_EQ(c.fovYDegrees(), 120.0f);
}

TEST(CameraController, AStillCameraIsNotWritten) {
    scene::Camera camera(topDown);
    int notifications = 0;
    const scene::Subscription token =
        camera.subscribe([&](const scene::CameraState&) { ++notifications; });
    CameraController c(topDown);
    for (int i = 0; i < 10; ++i) {
        c.update(1.0 / 60.0, camera);
    }
    EXPECT_EQ(notifications, 1) << "only the subscription's first call";
    c.setHeld(Move::Back, true);
    c.update(1.0 / 60.0, camera);
    c.update(1.0 / 60.0, camera);
    EXPECT_EQ(notifications, 3) << "one notification per frame that moved";
}

TEST(CameraController, LookingAlongUpStillHasADirection) {
    CameraController c({.eye = {0, 5, 0}, .target = {0, 0, 0}, .up = {0, 1, 0}});
    EXPECT_FLOAT_EQ(c.pitchDegrees(), -89.0f);
    EXPECT_NEAR(glm::length(c.direction()), 1.0f, 1e-6f);
    EXPECT_LT(c.direction().y, -0.99f);
}

TEST(CameraController, OrbitTurnsAboutTheTargetAtAFixedDistance) {
    CameraController c(topDown);
    scene::Camera camera(topDown);
    c.setMode(CameraMode::Orbit);
    expectNear(c.target(), {0, 0, 0});
    c.drag(300, -120); // 45 degrees of yaw, 18 of pitch
    c.update(1.0 / 60, camera);
    EXPECT_NEAR(glm::length(camera.desc().eye - camera.desc().target), 8.0f, 1e-4f);
    expectNear(camera.desc().target, {0, 0, 0});
    EXPECT_GT(glm::length(camera.desc().eye - topDown.eye), 1.0f) << "the eye went round";
    expectNear(glm::normalize(camera.desc().target - camera.desc().eye), c.direction());
}

TEST(CameraController, OrbitScrollMovesNearerAndPanMovesBothTogether) {
    CameraController c(topDown);
    c.setMode(CameraMode::Orbit);
    const float fov = c.fovYDegrees();
    c.scroll(2);
    EXPECT_NEAR(c.distance(), 8.0f * 0.81f, 1e-4f);
    EXPECT_FLOAT_EQ(c.fovYDegrees(), fov) << "orbit zooms by distance, not by lens";
    const glm::vec3 eye = c.eye(), target = c.target();
    c.pan(100, 0); // the scene follows the cursor to the right: the eye moves left, -x
    expectNear(c.eye() - eye, c.target() - target);
    EXPECT_LT(c.eye().x, eye.x);
    EXPECT_NEAR(glm::length(c.eye() - eye), 100 * 0.002f * c.distance(), 1e-4f);
}

TEST(CameraController, SwitchingToOrbitKeepsTheView) {
    CameraController c(topDown);
    c.setAngles(30.0f, 10.0f);
    const glm::vec3 eye = c.eye(), direction = c.direction();
    c.setMode(CameraMode::Orbit);
    expectNear(c.eye(), eye);
    expectNear(c.direction(), direction);
    expectNear(c.target(), eye + direction * 8.0f, 1e-4f);
    c.setMode(CameraMode::Fly);
    expectNear(c.eye(), eye);
}

TEST(CameraController, LookAtPointsTheCameraAndKeepsTheMode) {
    CameraController c(topDown);
    c.setMode(CameraMode::Orbit);
    c.lookAt({3, 4, 0}, {0, 0, 0});
    EXPECT_EQ(c.mode(), CameraMode::Orbit);
    expectNear(c.eye(), {3, 4, 0});
    expectNear(c.direction(), glm::normalize(glm::vec3(-3, -4, 0)));
    EXPECT_NEAR(c.distance(), 5.0f, 1e-5f);
}

} // namespace
} // namespace shadelab::viewer
