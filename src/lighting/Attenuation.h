// SPDX-License-Identifier: MIT
#pragma once
// A point or spot light's attenuation with distance (LIGHTING.md, Notation), in double:
// att = 1 / (kc + kl d + kq d^2). Beside the spot's cone factor (lighting/Spot.h): the CPU
// reference reads both from here, and shaders/lighting.glsl computes the same in GLSL, which
// the reference tests hold the GPU to.

#include <glm/vec3.hpp>

namespace shadelab::lighting {

// k = [kc, kl, kq]; the loader keeps kc + kl d + kq d^2 > 0 for every d >= 0.
inline double attenuation(const glm::dvec3& k, double d) {
    return 1.0 / (k.x + k.y * d + k.z * d * d);
}

} // namespace shadelab::lighting
