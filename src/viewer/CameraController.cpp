// SPDX-License-Identifier: MIT
#include "viewer/CameraController.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

namespace shadelab::viewer {

CameraController::CameraController(const scene::CameraDesc& desc, CameraControls controls)
    : controls_(controls) {
    reset(desc);
}

void CameraController::reset(const scene::CameraDesc& desc) {
    eye_ = desc.eye;
    fovYDegrees_ = desc.fovYDegrees;
    up_ = glm::normalize(desc.up);
    const glm::vec3 direction = glm::normalize(desc.target - desc.eye);
    // Yaw 0 is the initial direction flattened onto the plane perpendicular to up, so the
    // scene's own camera (e.g. four-spheres looking straight down with up = -z) is yaw 0 and
    // pitch 0 whatever its orientation, and the first drag turns it from where it was.
    glm::vec3 flat = direction - glm::dot(direction, up_) * up_;
    if (glm::length(flat) < 1e-6f) {
        // Looking along up itself: any perpendicular will do as yaw 0.
        flat = std::abs(up_.x) < 0.9f ? glm::cross(up_, glm::vec3(1, 0, 0))
                                      : glm::cross(up_, glm::vec3(0, 1, 0));
    }
    forward0_ = glm::normalize(flat);
    right0_ = glm::normalize(glm::cross(forward0_, up_));
    yawDegrees_ = 0.0f;
    pitchDegrees_ = glm::degrees(std::asin(std::clamp(glm::dot(direction, up_), -1.0f, 1.0f)));
    pitchDegrees_ =
        std::clamp(pitchDegrees_, -controls_.maxPitchDegrees, controls_.maxPitchDegrees);
    held_.fill(false);
    centre_ = desc.target;
    distance_ = std::clamp(glm::length(desc.target - desc.eye), controls_.minDistance,
                           controls_.maxDistance);
    changed_ = false; // the scene's camera is already right; writing it back would notify
}

void CameraController::setHeld(Move move, bool held) {
    held_[static_cast<std::size_t>(move)] = held;
}

void CameraController::drag(double dxPixels, double dyPixels) {
    if (dxPixels == 0.0 && dyPixels == 0.0) {
        return;
    }
    setAngles(yawDegrees_ + static_cast<float>(dxPixels) * controls_.degreesPerPixel,
              pitchDegrees_ - static_cast<float>(dyPixels) * controls_.degreesPerPixel);
}

void CameraController::scroll(double offset) {
    if (mode_ == CameraMode::Fly) {
        setFovY(fovYDegrees_ - static_cast<float>(offset) * controls_.fovStepDegrees);
        return;
    }
    distance_ = std::clamp(distance_ * std::pow(controls_.zoomPerNotch, static_cast<float>(offset)),
                           controls_.minDistance, controls_.maxDistance);
    placeEyeOnOrbit();
}

void CameraController::pan(double dxPixels, double dyPixels) {
    // Grab-the-scene convention: the scene follows the cursor, so the eye moves against it.
    const glm::vec3 screenUp = glm::cross(right(), direction());
    const glm::vec3 shift =
        (-static_cast<float>(dxPixels) * right() + static_cast<float>(dyPixels) * screenUp) *
        (controls_.panPerPixel * distance_);
    eye_ += shift;
    centre_ += shift;
    changed_ = true;
}

void CameraController::setMode(CameraMode mode) {
    if (mode == mode_) {
        return;
    }
    mode_ = mode;
    if (mode == CameraMode::Orbit) {
        // Orbit what is straight ahead, as far away as the last orbit (or the scene's target).
        centre_ = eye_ + direction() * distance_;
    }
    changed_ = true;
}

glm::vec3 CameraController::target() const {
    return mode_ == CameraMode::Orbit ? centre_ : eye_ + direction();
}

void CameraController::placeEyeOnOrbit() {
    eye_ = centre_ - direction() * distance_;
    changed_ = true;
}

void CameraController::setEye(const glm::vec3& eye) {
    eye_ = eye;
    changed_ = true;
}

void CameraController::setAngles(float yawDegrees, float pitchDegrees) {
    yawDegrees_ = std::remainder(yawDegrees, 360.0f);
    pitchDegrees_ = std::clamp(pitchDegrees, -controls_.maxPitchDegrees, controls_.maxPitchDegrees);
    changed_ = true;
    if (mode_ == CameraMode::Orbit) {
        placeEyeOnOrbit();
    }
}

void CameraController::lookAt(const glm::vec3& eye, const glm::vec3& target) {
    if (glm::length(target - eye) < 1e-6f) {
        return; // no direction to look in; the panel's fields are mid-edit
    }
    scene::CameraDesc desc;
    desc.eye = eye;
    desc.target = target;
    desc.up = up_;
    desc.fovYDegrees = fovYDegrees_;
    const CameraMode mode = mode_;
    const auto held = held_;
    mode_ = CameraMode::Fly; // reset() is mode-free; the mode comes back below
    reset(desc);
    mode_ = mode;
    held_ = held;
    changed_ = true;
}

void CameraController::setFovY(float fovYDegrees) {
    fovYDegrees_ = std::clamp(fovYDegrees, controls_.minFovDegrees, controls_.maxFovDegrees);
    changed_ = true;
}

glm::vec3 CameraController::direction() const {
    const float yaw = glm::radians(yawDegrees_);
    const float pitch = glm::radians(pitchDegrees_);
    return glm::normalize(std::cos(pitch) * (std::cos(yaw) * forward0_ + std::sin(yaw) * right0_) +
                          std::sin(pitch) * up_);
}

glm::vec3 CameraController::right() const {
    return glm::normalize(glm::cross(direction(), up_));
}

void CameraController::update(double dtSeconds, scene::Camera& camera) {
    auto held = [this](Move m) { return held_[static_cast<std::size_t>(m)] ? 1.0f : 0.0f; };
    const glm::vec3 velocity = (held(Move::Forward) - held(Move::Back)) * direction() +
                               (held(Move::Right) - held(Move::Left)) * right() +
                               (held(Move::Up) - held(Move::Down)) * up_;
    if (velocity != glm::vec3(0.0f)) {
        // Not normalised: W+D moves faster along the diagonal, as in the course's code, and a
        // single key moves exactly speed * dt, which the replay tests rely on.
        const glm::vec3 step = velocity * controls_.speed * static_cast<float>(dtSeconds);
        eye_ += step;
        centre_ += step; // orbit mode carries its centre along
        changed_ = true;
    }
    if (!changed_) {
        return;
    }
    changed_ = false;
    scene::CameraDesc desc = camera.desc();
    desc.eye = eye_;
    desc.target = target();
    desc.up = up_;
    desc.fovYDegrees = fovYDegrees_;
    camera.setDesc(desc);
}

} // namespace shadelab::viewer
