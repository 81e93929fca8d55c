// SPDX-License-Identifier: MIT
#pragma once
// The C++ mirror of the two std140 uniform blocks of shaders/lighting.glsl, shared by every
// program: Camera at binding 0, Lights at binding 1. std140 fixes every offset, so these
// structs can be copied into the buffer byte for byte. Every array element of std140 takes
// 16 bytes, whatever its type; that is why scalars and vec3s travel as vec4s here.
// No GL here: packing is plain data, testable without a context.

#include <cstddef>
#include <cstdint>
#include <string>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "scene/Camera.h"
#include "scene/Lights.h"

namespace shadelab::render {

inline constexpr unsigned cameraBlockBinding = 0;
inline constexpr unsigned lightsBlockBinding = 1;
// MAX_LIGHTS of lighting.glsl: the composer #defines it from this.
inline constexpr std::size_t maxShaderLights = scene::maxLights;

// What the Lights block's type array holds; the composer #defines LIGHT_POINT, LIGHT_DIRECTIONAL
// and LIGHT_SPOT from these (glslLightDefines), so the C++ and the GLSL share one list.
enum class GlslLightType : std::int32_t {
    Point = 0,
    Directional = 1,
    Spot = 2, // spot lights and the flashlight, which the light set places at the eye
};
// "#define MAX_LIGHTS 16\n#define LIGHT_POINT 0\n...": what lighting.glsl reads.
std::string glslLightDefines();

struct CameraBlock {
    glm::mat4 view;       // offset 0
    glm::mat4 projection; // offset 64
    glm::vec3 eye;        // offset 128
    float padding = 0.0f; // std140 rounds the block up to a multiple of 16
};
static_assert(sizeof(CameraBlock) == 144);

struct LightsBlock {
    glm::vec3 ambient;                      // offset 0
    std::int32_t count = 0;                 // offset 12: a scalar may follow a vec3 in std140
    glm::ivec4 type[maxShaderLights];       // x only
    glm::vec4 position[maxShaderLights];    // xyz
    glm::vec4 direction[maxShaderLights];   // xyz, the way the light travels
    glm::vec4 color[maxShaderLights];       // xyz
    glm::vec4 attenuation[maxShaderLights]; // kc, kl, kq
    glm::vec4 cosInner[maxShaderLights];    // x only
    glm::vec4 cosOuter[maxShaderLights];    // x only
};
static_assert(sizeof(LightsBlock) == 16 + 7 * 16 * maxShaderLights);

CameraBlock packCamera(const scene::CameraState& state);
// Only enabled lights, at most maxShaderLights of them; a flashlight goes as a spot, since the
// light set already placed it at the camera.
LightsBlock packLights(const scene::LightsState& state);

} // namespace shadelab::render
