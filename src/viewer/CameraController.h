// SPDX-License-Identifier: MIT
#pragma once
// Flies a scene::Camera the way the course does: the eye moves with W/A/S/D (forward, left,
// back, right) and Q/E (down, up); dragging the mouse turns the view direction, kept as two
// angles on a sphere of directions (yaw about the camera's up vector, pitch towards it);
// the target is eye + direction. The scroll wheel changes the vertical field of view.
//
// Orbit mode (key O) turns the same two angles about a centre instead: dragging moves the eye
// round the centre at a fixed distance, scrolling moves it nearer or farther, and panning
// (middle drag) moves centre and eye together across the view. The centre starts at the
// scene's target, so orbiting a scene turns it about the point its author looked at.
//
// No GLFW and no GL here: it is maths over a CameraDesc, tested without a window.

#include <array>

#include <glm/vec3.hpp>

#include "scene/Camera.h"

namespace shadelab::viewer {

enum class Move { Forward, Back, Left, Right, Down, Up };
enum class CameraMode { Fly, Orbit };

struct CameraControls {
    float speed = 2.5f;            // world units per second
    float degreesPerPixel = 0.15f; // mouse drag sensitivity
    float fovStepDegrees = 2.0f;   // per scroll-wheel notch
    float minFovDegrees = 5.0f;
    float maxFovDegrees = 120.0f;
    float maxPitchDegrees = 89.0f; // short of the pole, where yaw would lose its meaning
    float zoomPerNotch = 0.9f;     // orbit: the distance is multiplied by this per notch in
    float panPerPixel = 0.002f;    // pan: a pixel moves this share of the orbit distance
    float minDistance = 0.05f;     // orbit: nearest and farthest eye from the centre
    float maxDistance = 1000.0f;
};

class CameraController {
public:
    explicit CameraController(const scene::CameraDesc& desc, CameraControls controls = {});

    // Starts again from a camera (a new scene); nothing is held any more.
    void reset(const scene::CameraDesc& desc);

    void setHeld(Move move, bool held);
    void releaseAll() { held_.fill(false); }
    // Mouse motion in pixels while a button is down: right turns right, down looks down.
    void drag(double dxPixels, double dyPixels);
    // Scroll-wheel offset: positive (away from the user) zooms in (fly: fovY; orbit: nearer).
    void scroll(double offset);
    // Middle-button motion in pixels: the view slides with the cursor (both modes).
    void pan(double dxPixels, double dyPixels);

    void setMode(CameraMode mode);
    CameraMode mode() const { return mode_; }
    // What the camera looks at: the orbit centre, or one unit ahead when flying.
    glm::vec3 target() const;
    const glm::vec3& up() const { return up_; }
    float distance() const { return distance_; }

    void setEye(const glm::vec3& eye);
    // Looks from `eye` at `target` (the panel's fields); the orbit centre becomes `target`.
    void lookAt(const glm::vec3& eye, const glm::vec3& target);
    void setAngles(float yawDegrees, float pitchDegrees);
    void setFovY(float fovYDegrees);

    // Moves the eye by speed * dt along the held directions, then writes the camera only if
    // anything changed since the last update, so a still camera notifies nobody.
    void update(double dtSeconds, scene::Camera& camera);

    const glm::vec3& eye() const { return eye_; }
    glm::vec3 direction() const; // unit length
    glm::vec3 right() const;     // unit length, perpendicular to direction() and up
    float yawDegrees() const { return yawDegrees_; }
    float pitchDegrees() const { return pitchDegrees_; }
    float fovYDegrees() const { return fovYDegrees_; }
    CameraControls& controls() { return controls_; }

private:
    CameraControls controls_;
    // The sphere of directions: yaw turns from forward0_ towards right0_ about up_.
    glm::vec3 up_{0.0f, 1.0f, 0.0f};
    glm::vec3 forward0_{0.0f, 0.0f, -1.0f};
    glm::vec3 right0_{1.0f, 0.0f, 0.0f};
    glm::vec3 eye_{0.0f};
    float yawDegrees_ = 0.0f;
    float pitchDegrees_ = 0.0f;
    float fovYDegrees_ = 60.0f;
    std::array<bool, 6> held_{};
    CameraMode mode_ = CameraMode::Fly;
    glm::vec3 centre_{0.0f}; // orbit mode's centre
    float distance_ = 1.0f;  // from the eye to the centre, kept in fly mode for the next orbit
    void placeEyeOnOrbit();
    bool changed_ = false;
};

} // namespace shadelab::viewer
