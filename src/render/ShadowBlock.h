// SPDX-License-Identifier: MIT
#pragma once
// The C++ mirror of the std140 block Shadows of shaders/shadows.glsl (binding 2), read only by
// the SHADOWS variant of the lighting programs. Plain data, no GL.

#include <cstdint>

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include "render/ShadowFitting.h"
#include "render/UniformBlocks.h"
#include "scene/Scene.h"

namespace shadelab::render {

inline constexpr unsigned shadowsBlockBinding = 3; // 0 camera, 1 lights, 2 material
inline constexpr std::size_t maxShadowLights = scene::maxShadowLights; // MAX_SHADOW_LIGHTS
inline constexpr std::size_t maxShadowLayers = 6 * maxShadowLights;    // MAX_SHADOW_LAYERS
// The texture unit of the sampler2DArrayShadow uShadowMaps (the surface texture takes 0).
inline constexpr int shadowTextureUnit = 5;

struct ShadowsBlock {
    glm::mat4 matrix[maxShadowLayers];   // world -> a layer's clip space
    glm::ivec4 ofLight[maxShaderLights]; // x: the light's shadow slot, -1 for none
    // x: normal offset in texels, y: texel size (per unit distance for a perspective map).
    // The slots' count, kinds and layers are compiled in (render/ShadowLayout.h).
    glm::vec4 bias[maxShadowLights];
    glm::vec4 lightPosition[maxShadowLights]; // xyz: a positional light's place, or the unit
                                              // vector towards a directional one
    glm::vec4 filter{0.0f};                   // x: PCF radius in texels, y: 1 / map size
};
static_assert(sizeof(ShadowsBlock) ==
              64 * maxShadowLayers + 16 * maxShaderLights + 2 * 16 * maxShadowLights + 16);

// One shadow-casting light as the maps hold it.
struct ShadowSlot {
    int light = 0;      // index among the lights the Lights block holds (enabled ones)
    int firstLayer = 0; // of the depth array texture
    std::vector<ShadowView> views;
    glm::vec3 position{0.0f};
    glm::vec3 direction{0.0f, -1.0f, 0.0f}; // the way a directional light travels
    scene::LightType type = scene::LightType::Directional;
    float normalOffsetTexels = 1.0f;
};

ShadowsBlock packShadows(const std::vector<ShadowSlot>& slots, const scene::ShadowMaps& maps);

} // namespace shadelab::render
