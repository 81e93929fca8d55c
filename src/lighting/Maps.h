// SPDX-License-Identifier: MIT
#pragma once
// What a material's maps do to its parameters at one point (docs/lighting.md, "Maps"), in
// double for the CPU reference; shaders/maps.glsl is the GLSL twin, and the composer picks
// its lines from the same rules (render/ShaderComposer.cpp, mapDefines).
//
// A specular map multiplies rs, or f0 for a model that reads f0 (cook-torrance). A roughness
// map multiplies the model's own roughness-like parameters: h (phong, blinn), roughness
// (cook-torrance), smoothness (strauss), alphaX and alphaY (ward), nu and nv
// (ashikhmin-shirley); a parameter that must stay > 0 is kept at least minimumRoughness.
// Models that read none of them (constant, lambert) are unchanged.

#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "lighting/Material.h"

namespace shadelab::lighting {

inline constexpr double minimumRoughness = 0.001;

// Whether the specular map of `model` multiplies f0 (else rs).
bool specularMapTargetsF0(ModelId model);
// The keys of the parameters a roughness map multiplies for `model`, each with whether it
// must stay > 0 (kept at minimumRoughness or above).
struct RoughnessTarget {
    std::string_view key;
    bool positive;
};
std::vector<RoughnessTarget> roughnessMapTargets(ModelId model);

// The material at a point, its specular map value s (linear rgb) applied.
void applySpecularMap(Material& m, const glm::dvec3& s);
// The material at a point, its roughness map value g (linear, the red channel) applied.
void applyRoughnessMap(Material& m, double g);

} // namespace shadelab::lighting
