#include "render/UniformBlocks.h"

#include <cmath>

#include <glm/trigonometric.hpp>

namespace shadelab::render {
namespace {

// LIGHT_POINT, LIGHT_DIRECTIONAL and LIGHT_SPOT of lighting.glsl.
int glslLightType(scene::LightType type) {
    switch (type) {
    case scene::LightType::Point:
        return 0;
    case scene::LightType::Directional:
        return 1;
    case scene::LightType::Spot:
    case scene::LightType::Flashlight:
        return 2;
    }
    return 0;
}

} // namespace

CameraBlock packCamera(const scene::CameraState& state) {
    return {state.view, state.projection, state.eye};
}

LightsBlock packLights(const scene::LightsState& state) {
    LightsBlock block{};
    block.ambient = state.ambient;
    std::size_t n = 0;
    for (const scene::Light& light : state.lights) {
        // Lights that are switched off are not sent at all, so the shader loops over lit ones.
        if (!light.enabled || n == maxShaderLights) {
            continue;
        }
        block.type[n] = glm::ivec4(glslLightType(light.type), 0, 0, 0);
        block.position[n] = glm::vec4(light.position, 0.0f);
        block.direction[n] = glm::vec4(light.direction, 0.0f);
        block.color[n] = glm::vec4(light.color, 0.0f);
        block.attenuation[n] = glm::vec4(light.attenuation, 0.0f);
        block.cosInner[n] = glm::vec4(std::cos(glm::radians(light.innerDegrees)), 0, 0, 0);
        block.cosOuter[n] = glm::vec4(std::cos(glm::radians(light.outerDegrees)), 0, 0, 0);
        ++n;
    }
    block.count = static_cast<std::int32_t>(n);
    return block;
}

} // namespace shadelab::render
