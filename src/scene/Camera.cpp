// SPDX-License-Identifier: MIT
#include "scene/Camera.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace shadelab::scene {

CameraState computeCameraState(const CameraDesc& desc, float aspectRatio) {
    return CameraState{
        glm::lookAt(desc.eye, desc.target, desc.up),
        glm::perspective(glm::radians(desc.fovYDegrees), aspectRatio, desc.near, desc.far),
        desc.eye, glm::normalize(desc.target - desc.eye)};
}

Camera::Camera(const CameraDesc& desc)
    : desc_(desc), state_(computeCameraState(desc_, aspectRatio_)) {}

void Camera::setDesc(const CameraDesc& desc) {
    desc_ = desc;
    update();
}

void Camera::setAspectRatio(float widthOverHeight) {
    aspectRatio_ = widthOverHeight;
    update();
}

void Camera::lookAt(const glm::vec3& eye, const glm::vec3& target) {
    desc_.eye = eye;
    desc_.target = target;
    update();
}

void Camera::setFovY(float fovYDegrees) {
    desc_.fovYDegrees = fovYDegrees;
    update();
}

void Camera::setProjectionOverride(std::optional<glm::mat4> projection) {
    projectionOverride_ = projection;
    update();
}

CameraState Camera::stateAt(float widthOverHeight) const {
    CameraState state = computeCameraState(desc_, widthOverHeight);
    if (projectionOverride_) {
        state.projection = *projectionOverride_;
    }
    return state;
}

void Camera::update() {
    const CameraState next = stateAt(aspectRatio_);
    if (next.view == state_.view && next.projection == state_.projection &&
        next.eye == state_.eye && next.forward == state_.forward) {
        return; // nothing changed, so nobody needs to upload anything
    }
    state_ = next;
    subject_.notify(state_);
}

} // namespace shadelab::scene
