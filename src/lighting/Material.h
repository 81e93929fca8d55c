// SPDX-License-Identifier: MIT
#pragma once
// Material: every parameter of every lighting model, each with the default of LIGHTING.md.
// lighting/Parameters.h has a row for each field, which every reader and writer iterates.
//
// One struct holds them all so that a material can be switched between models at run time
// (SCENE_FORMAT.md: "a parameter that the chosen model does not use is allowed, and ignored").

#include <cstdint>

#include <glm/vec3.hpp>

namespace shadelab::lighting {

// Index into models() (lighting/Registry.h). Stable for one build of the program.
using ModelId = std::uint8_t;

enum class Shading : std::uint8_t { Flat, Gouraud, Phong };
enum class Distribution : std::uint8_t { Beckmann, Ggx };
// How the surface's alpha is used (docs/lighting.md, "Transparency"): ignored, blended over
// what is behind, or a cut-out at alphaCutoff.
enum class AlphaMode : std::uint8_t { Opaque, Blend, Mask };

struct Material {
    ModelId model = 2; // phong: Registry.cpp asserts that entry 2 is phong (defaultModel())
    Shading shading = Shading::Phong;

    glm::vec3 ra{0.1f};                   // ambient reflectance
    glm::vec3 rd{0.385f, 0.647f, 0.812f}; // diffuse: "the object's colour"
    glm::vec3 rs{1.0f};                   // specular reflectance
    float h = 32.0f;                      // Phong / Blinn shininess exponent, >= 0

    float roughness = 0.3f; // Cook-Torrance m, > 0
    glm::vec3 f0{0.04f};    // Cook-Torrance Fresnel reflectance at normal incidence
    Distribution distribution = Distribution::Beckmann;

    float smoothness = 0.5f;   // Strauss s, in [0, 1]
    float metalness = 0.0f;    // Strauss m, in [0, 1]
    float transparency = 0.0f; // Strauss t, in [0, 1]

    float alphaX = 0.1f; // Ward roughness along the tangent, > 0
    float alphaY = 0.4f; // Ward roughness along the bitangent, > 0

    float nu = 10.0f;  // Ashikhmin-Shirley exponent along the tangent, >= 0
    float nv = 100.0f; // Ashikhmin-Shirley exponent along the bitangent, >= 0

    // Surface rows that no model's formula reads, so no model lists them and presets keep them
    // (docs/lighting.md, "Maps"): every model, every mode.
    glm::vec3 emissive{0.0f};    // added to the displayed colour, unlit; times an emissiveMap
    float normalStrength = 1.0f; // scales a normal map's tangent-plane tilt, in [0, 8]
    // Transparency (docs/lighting.md, "Transparency"): the surface's alpha is opacity times the
    // colour texture's alpha; alphaMode says what it does, opaque (the default) nothing.
    float opacity = 1.0f; // in [0, 1]
    AlphaMode alphaMode = AlphaMode::Opaque;
    float alphaCutoff = 0.5f; // mask: alpha below it is cut out, in [0, 1]

#ifdef SHADELAB_TEST_PARAMETER
    float testGloss = 0.25f; // only in the build of tests/parameter-row (lighting/Parameters.cpp)
#endif

    // The renderer skips a material upload when the program already holds an equal one.
    bool operator==(const Material&) const = default;
};

} // namespace shadelab::lighting
