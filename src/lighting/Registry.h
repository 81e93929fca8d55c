// SPDX-License-Identifier: MIT
#pragma once
// The registry of lighting models: the one table that names each model, its parameters,
// its C++ reference function and its GLSL function. Adding a model is one entry here, one
// function in lighting/Models.cpp and one in shaders/models.glsl (docs/architecture.md).

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "lighting/Frame.h"
#include "lighting/Material.h"

namespace shadelab::lighting {

// c(L) of LIGHTING.md for one light: what multiplies att * Li. Frame.L is that light's direction.
using ReflectFunction = glm::dvec3 (*)(const Material&, const Frame&);
// The ambient term A, given the scene's ambient intensity Ia.
using AmbientFunction = glm::dvec3 (*)(const Material&, const glm::dvec3& ambientIntensity);

// A model's preset: the parameters that show it at its best on the compare sphere and on
// four-spheres, where LIGHTING.md's defaults (the defaults of a scene file) do not. A preset
// is data: rows of (parameter, value) for the parameters it changes. withPreset() resets every
// parameter the model reads but rd (the object's colour) to its default, then applies the rows.
struct PresetValue {
    std::string_view key; // a row of lighting/Parameters.h that the model reads, never rd
    glm::vec3 value;      // as lighting::valueOf: a scalar in x, y and z
};
// `ambient` replaces the scene's Ia only for a model whose look depends on it (Strauss, whose
// ambient term is rd (1 - s^3)(1 - t) and washes the shadow side out at the default Ia = 1).
struct Preset {
    std::span<const PresetValue> values;
    std::optional<float> ambient; // Ia as a grey; empty: the scene's own
};

struct ModelInfo {
    std::string_view name;         // as written in scene files and on the command line
    std::string_view summary;      // one line for `shadelab models`
    std::string_view glslFunction; // the function in shaders/models.glsl that computes c(L)
    std::string_view glslAmbient;  // the function in shaders/models.glsl that computes A
    std::span<const std::string_view> parameters; // scene-file keys the model reads
    ReflectFunction reflect;
    AmbientFunction ambient;
    bool usesLights;    // false only for `constant`
    bool reciprocal;    // Helmholtz reciprocity holds for the BRDF (tests check it)
    bool needsTangents; // anisotropic models read Frame.T and Frame.B
    Preset preset;      // --preset and the viewer's model keys
};

std::span<const ModelInfo> models();
const ModelInfo& model(ModelId id);
std::optional<ModelId> findModel(std::string_view name);
ModelId defaultModel(); // phong

// `material` with the preset of its model: every parameter the model reads but rd.
Material withPreset(const Material& material);

std::string_view shadingName(Shading shading);
std::optional<Shading> findShading(std::string_view name);
inline constexpr Shading allShadings[] = {Shading::Flat, Shading::Gouraud, Shading::Phong};
// Their names in that order, for the command line's checks, the viewer's menu and the page.
std::vector<std::string> shadingNames();

std::string_view distributionName(Distribution distribution);
std::optional<Distribution> findDistribution(std::string_view name);

} // namespace shadelab::lighting
