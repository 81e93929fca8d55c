// SPDX-License-Identifier: MIT
#include "render/UniformBlocks.h"

#include <cmath>

#include <glm/trigonometric.hpp>

namespace shadelab::render {
namespace {

GlslLightType glslLightType(scene::LightType type) {
    switch (type) {
    case scene::LightType::Point:
        return GlslLightType::Point;
    case scene::LightType::Directional:
        return GlslLightType::Directional;
    case scene::LightType::Spot:
    case scene::LightType::Flashlight:
        return GlslLightType::Spot;
    }
    return GlslLightType::Point;
}

std::string define(const char* name, long long value) {
    return std::string("#define ") + name + " " + std::to_string(value) + "\n";
}

} // namespace

std::string glslLightDefines() {
    return define("MAX_LIGHTS", static_cast<long long>(maxShaderLights)) +
           define("LIGHT_POINT", static_cast<int>(GlslLightType::Point)) +
           define("LIGHT_DIRECTIONAL", static_cast<int>(GlslLightType::Directional)) +
           define("LIGHT_SPOT", static_cast<int>(GlslLightType::Spot));
}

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
        block.type[n] = glm::ivec4(static_cast<int>(glslLightType(light.type)), 0, 0, 0);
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
