// SPDX-License-Identifier: MIT
#include "scene/Lights.h"

#include <stdexcept>
#include <string>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

namespace shadelab::scene {

Light Light::point(const glm::vec3& position, const glm::vec3& color,
                   const glm::vec3& attenuation) {
    Light l;
    l.type = LightType::Point;
    l.position = position;
    l.color = color;
    l.attenuation = attenuation;
    return l;
}

Light Light::directional(const glm::vec3& direction, const glm::vec3& color) {
    Light l;
    l.type = LightType::Directional;
    l.direction = direction;
    l.color = color;
    return l;
}

Light Light::spot(const glm::vec3& position, const glm::vec3& direction, float innerDegrees,
                  float outerDegrees, const glm::vec3& color, const glm::vec3& attenuation) {
    Light l = point(position, color, attenuation);
    l.type = LightType::Spot;
    l.direction = direction;
    l.innerDegrees = innerDegrees;
    l.outerDegrees = outerDegrees;
    return l;
}

Light Light::flashlight(float innerDegrees, float outerDegrees, const glm::vec3& color,
                        const glm::vec3& attenuation) {
    Light l =
        spot(glm::vec3(0.0f), {0.0f, 0.0f, -1.0f}, innerDegrees, outerDegrees, color, attenuation);
    l.type = LightType::Flashlight;
    return l;
}

Light placedFlashlight(const Light& flashlight, const glm::vec3& eye, const glm::vec3& forward) {
    Light placed = flashlight;
    placed.position = eye;
    placed.direction = forward;
    return placed;
}

Light placedOnObject(const Light& attached, const glm::mat4& world) {
    Light placed = attached;
    placed.position = glm::vec3(world * glm::vec4(attached.localPosition, 1.0f));
    placed.direction = glm::normalize(glm::mat3(world) * attached.localDirection);
    return placed;
}

LightSet::LightSet(LightSet&& other) noexcept
    : state_(std::move(other.state_)), subject_(std::move(other.subject_)),
      self_(std::move(other.self_)), cameraSubscription_(std::move(other.cameraSubscription_)),
      lastCamera_(std::move(other.lastCamera_)) {
    *self_ = this;
    other.self_ = std::make_shared<LightSet*>(&other);
}

LightSet& LightSet::operator=(LightSet&& other) noexcept {
    if (this != &other) {
        cameraSubscription_.reset();
        state_ = std::move(other.state_);
        subject_ = std::move(other.subject_);
        self_ = std::move(other.self_);
        cameraSubscription_ = std::move(other.cameraSubscription_);
        lastCamera_ = std::move(other.lastCamera_);
        *self_ = this;
        other.self_ = std::make_shared<LightSet*>(&other);
    }
    return *this;
}

Light LightSet::placedAtCamera(const Light& light) const {
    if (light.type != LightType::Flashlight || !lastCamera_) {
        return light;
    }
    return placedFlashlight(light, lastCamera_->eye, lastCamera_->forward);
}

void LightSet::set(std::size_t index, const Light& light) {
    Light& current = state_.lights.at(index);
    const Light next = placedAtCamera(light);
    if (current == next) {
        return;
    }
    current = next;
    subject_.notify(state_);
}

void LightSet::add(const Light& light) {
    if (state_.lights.size() >= maxLights) {
        throw std::length_error("a scene holds at most " + std::to_string(maxLights) + " lights");
    }
    state_.lights.push_back(placedAtCamera(light));
    subject_.notify(state_);
}

void LightSet::setAmbient(const glm::vec3& ambient) {
    if (ambient == state_.ambient) {
        return;
    }
    state_.ambient = ambient;
    subject_.notify(state_);
}

void LightSet::setAll(LightsState state) {
    state_ = std::move(state);
    for (Light& light : state_.lights) {
        light = placedAtCamera(light);
    }
    subject_.notify(state_);
}

void LightSet::carryFlashlights(Camera& camera) {
    std::weak_ptr<LightSet*> where = self_;
    // The camera calls at once with its current state, which places every flashlight.
    cameraSubscription_ = camera.subscribe([where](const CameraState& state) {
        if (auto self = where.lock()) {
            (*self)->followCamera(state);
        }
    });
}

void LightSet::placeAttached(const std::vector<glm::mat4>& worldMatrices) {
    bool moved = false;
    for (Light& light : state_.lights) {
        if (light.attachedTo < 0 ||
            static_cast<std::size_t>(light.attachedTo) >= worldMatrices.size()) {
            continue;
        }
        const Light placed =
            placedOnObject(light, worldMatrices[static_cast<std::size_t>(light.attachedTo)]);
        if (!(placed == light)) {
            light = placed;
            moved = true;
        }
    }
    if (moved) {
        subject_.notify(state_);
    }
}

void LightSet::followCamera(const CameraState& camera) {
    lastCamera_ = camera;
    bool moved = false;
    for (Light& light : state_.lights) {
        if (light.type != LightType::Flashlight) {
            continue;
        }
        const Light placed = placedFlashlight(light, camera.eye, camera.forward);
        if (!(placed == light)) {
            light = placed;
            moved = true;
        }
    }
    if (moved) {
        subject_.notify(state_);
    }
}

} // namespace shadelab::scene
