// SPDX-License-Identifier: MIT
#pragma once
// The environment light (docs/lighting.md, "Environment light"): how each model reflects the
// sky, as two lobes, and the integrals that the lobes are weights of.
//
//   C_env = intensity * (diffuse (.) E(N) + specular (.) S(R, roughness, distribution))
//
// E(N) = (1/pi) * integral of L(l) (N.l)+ dl is the sky's cosine-weighted mean, so that a
// uniform sky of 1 gives 1, as a white light straight above does (LIGHTING.md's brightness
// convention). S(R, m, D) is the sky prefiltered around the mirror direction R by the
// distribution D of roughness m, with N = V = R (the split sum's first factor). For
// cook-torrance the specular weight is rs (.) (f0 A + B), A and B the split sum's second factor.
//
// The renderer prefilters the sky into textures (render/EnvironmentMaps.h); the CPU reference
// integrates the sky itself by brute force (reference/EnvironmentIntegrals.h). Each function
// here has a GLSL twin in shaders/environment.glsl.

#include <string_view>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "lighting/Frame.h"
#include "lighting/Material.h"

namespace shadelab::lighting {

struct EnvironmentLobes {
    glm::dvec3 diffuse{0.0};  // times E(N)
    glm::dvec3 specular{0.0}; // times S(R, roughness, distribution)
    double roughness = 1.0;   // the specular lobe's m, in [0, 1]
    Distribution distribution = Distribution::Beckmann;
    bool splitSum = false; // cook-torrance: specular also times f0 A + B at (N.V, roughness)
};

// A model's rule: the lobes at the frame's N and V (L is not read).
using EnvironmentFunction = EnvironmentLobes (*)(const Material&, const Frame&);

EnvironmentLobes environmentNone(const Material& m, const Frame& f); // constant: unlit
EnvironmentLobes environmentLambert(const Material& m, const Frame& f);
EnvironmentLobes environmentPhong(const Material& m, const Frame& f);
EnvironmentLobes environmentBlinn(const Material& m, const Frame& f);
EnvironmentLobes environmentCookTorrance(const Material& m, const Frame& f);
EnvironmentLobes environmentStrauss(const Material& m, const Frame& f);
EnvironmentLobes environmentWard(const Material& m, const Frame& f);
EnvironmentLobes environmentAshikhminShirley(const Material& m, const Frame& f);

// Each model's rule, by the model's name in the registry: its C++ function and the name of its
// GLSL twin. A model without one here gets none (the Registry test asks that each has one).
struct EnvironmentRule {
    std::string_view model;
    EnvironmentFunction lobes;
    std::string_view glslFunction;
    // False where the rule's specular lobe is always 0 (constant, Lambert): the shader then
    // skips the prefiltered sky's lookup, which would be multiplied by 0 (render/ShaderComposer).
    bool specular = true;
};
const EnvironmentRule& environmentRule(ModelId model);

// The Beckmann roughness whose lobe matches a Blinn lobe (N.H)^h near its peak:
// exp(-tan^2 / m^2) ~ cos^h gives m = sqrt(2 / (h + 2)). Phong's (R.V)^h is as wide as a
// Blinn lobe of 4h (the angle between R and V is twice that between N and H).
double blinnEquivalentRoughness(double h);
double phongEquivalentRoughness(double h);

// The share of a white sky that Phong's and Blinn's specular lobes reflect, (1/pi) times the
// lobe integrated over the lit hemisphere, taken where the eye looks along N, as the split sum
// takes Cook-Torrance's (docs/lighting.md, "Environment light"): Phong's (R.l)^h gives
// 2 / (h + 1), Blinn's (N.H)^h gives 8 (1 - 2^(-(h + 2) / 2)) / (h + 2). It weighs the
// prefiltered sky, so that a lobe reflects the sky as much as it reflects lights of the same
// strength, instead of mirroring all of it (rs = 1 made every default material white).
double phongSkyAlbedo(double h);
double blinnSkyAlbedo(double h);

// The i-th of n points of the Hammersley set in [0, 1)^2 (radical inverse base 2).
glm::dvec2 hammersley(unsigned i, unsigned n);
// A half vector drawn from D(h) (N.h), in the frame with N = +z, from a point of [0, 1)^2.
glm::dvec3 sampleHalfVector(Distribution distribution, double roughness, const glm::dvec2& xi);
// A direction drawn from (N.l) / pi, N = +z.
glm::dvec3 sampleCosine(const glm::dvec2& xi);
// Any unit vector orthogonal to unit n, and the third of the frame: world = x t + y b + z n.
void orthonormalBasis(const glm::dvec3& n, glm::dvec3& t, glm::dvec3& b);

// The split sum's second factor for this project's Cook-Torrance (D, G and Schlick's F of
// LIGHTING.md): the integral of FDG / (4 N.V) over l, with a white sky, is f0 A + B. Computed
// with `samples` points of D at N.V = nv.
glm::dvec2 splitSumBrdf(double nv, double roughness, Distribution distribution, unsigned samples);

// The roughness below which the lobe is a mirror (the GLSL's MIN_ROUGHNESS as well).
inline constexpr double minimumEnvironmentRoughness = 1e-3;

} // namespace shadelab::lighting
