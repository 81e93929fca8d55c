#include "scene/Lights.h"

#include <stdexcept>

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

static bool operator==(const Light& a, const Light& b) {
    return a.type == b.type && a.position == b.position && a.direction == b.direction &&
           a.color == b.color && a.attenuation == b.attenuation;
}

void LightSet::set(std::size_t index, const Light& light) {
    Light& current = state_.lights.at(index);
    if (current == light) {
        return;
    }
    current = light;
    subject_.notify(state_);
}

void LightSet::add(const Light& light) {
    if (state_.lights.size() >= maxLights) {
        throw std::length_error("a scene holds at most 16 lights");
    }
    state_.lights.push_back(light);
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
    subject_.notify(state_);
}

} // namespace shadelab::scene
