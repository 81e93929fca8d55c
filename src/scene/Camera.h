// SPDX-License-Identifier: MIT
#pragma once
// Camera: data and maths only. It knows no shader and calls no GL; programs observe it.
//
// The projection's aspect ratio is not the camera's to choose: it comes from the render target
// (setAspectRatio), so a resized window or a portrait PNG never deforms the picture.

#include <optional>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "scene/Observer.h"

namespace shadelab::scene {

// What observers receive: a value, never a reference to the camera.
struct CameraState {
    glm::mat4 view{1.0f};
    glm::mat4 projection{1.0f};
    glm::vec3 eye{0.0f};
    glm::vec3 forward{0.0f, 0.0f, -1.0f}; // normalize(target - eye): where a flashlight points
};

struct CameraDesc {
    glm::vec3 eye{0.0f, 0.0f, 5.0f};
    glm::vec3 target{0.0f};
    glm::vec3 up{0.0f, 1.0f, 0.0f};
    float fovYDegrees = 60.0f; // vertical field of view, strictly between 0 and 180
    float near = 0.1f;         // 0 < near < far, world units
    float far = 100.0f;
};

class Camera {
public:
    explicit Camera(const CameraDesc& desc = {});

    const CameraDesc& desc() const { return desc_; }
    float aspectRatio() const { return aspectRatio_; }
    const CameraState& state() const { return state_; }
    // The state through a target of another aspect ratio (a frame's: scene/Frame.h), with
    // the same projection override; the camera itself does not change.
    CameraState stateAt(float widthOverHeight) const;

    // Each setter notifies observers only when the resulting state actually changed.
    void setDesc(const CameraDesc& desc);
    void setAspectRatio(float widthOverHeight);
    void lookAt(const glm::vec3& eye, const glm::vec3& target);
    void setFovY(float fovYDegrees);

    // Teaching path for `shadelab pitfalls` only: a projection computed elsewhere (a fixed
    // aspect ratio, degrees passed as radians) replaces the correct one until reset.
    void setProjectionOverride(std::optional<glm::mat4> projection);

    // Observing does not change the camera, so a const camera can be observed.
    [[nodiscard]] Subscription subscribe(Subject<CameraState>::Observer observer) const {
        return subject_.subscribe(std::move(observer), state_);
    }
    std::size_t observerCount() const { return subject_.observerCount(); }

private:
    void update();

    CameraDesc desc_;
    float aspectRatio_ = 16.0f / 9.0f;
    std::optional<glm::mat4> projectionOverride_;
    CameraState state_;
    mutable Subject<CameraState> subject_; // its observers, not its state
};

// glm::perspective(radians(fovY), aspect, near, far) and glm::lookAt(eye, target, up).
CameraState computeCameraState(const CameraDesc& desc, float aspectRatio);

} // namespace shadelab::scene
