// SPDX-License-Identifier: MIT
#include "lighting/Registry.h"

#include <array>
#include <stdexcept>
#include <string>

#include "lighting/Models.h"
#include "lighting/Parameters.h"

namespace shadelab::lighting {
namespace {

using namespace std::string_view_literals;

constexpr std::array constantParams{"rd"sv};
constexpr std::array lambertParams{"ra"sv, "rd"sv};
constexpr std::array phongParams{"ra"sv, "rd"sv, "rs"sv, "h"sv};
constexpr std::array cookTorranceParams{"ra"sv,        "rd"sv, "rs"sv,
                                        "roughness"sv, "f0"sv, "distribution"sv};
constexpr std::array straussParams{"rd"sv, "smoothness"sv, "metalness"sv, "transparency"sv};
constexpr std::array wardParams{"ra"sv, "rd"sv, "rs"sv, "alphaX"sv, "alphaY"sv};
constexpr std::array ashikhminShirleyParams{"ra"sv, "rd"sv, "rs"sv, "nu"sv, "nv"sv};

// Presets, chosen by eye on the compare sphere and four-spheres (docs/lighting.md, "Presets").
// A model whose defaults already look like the model keeps them.
const Preset keepDefaults{};
// Blinn's (N.H)^h is wider than Phong's (R.V)^h for the same h; about 4h gives the same spot.
const PresetValue blinnValues[] = {{"h", glm::vec3(128.0f)}};
// At m = 0.3 the Beckmann lobe spreads F0 = 0.04 so thin that the highlight adds ~20/255.
const PresetValue cookTorranceValues[] = {{"roughness", glm::vec3(0.1f)}};
// Ia = 1 lights the shadow side as brightly as the lit one; s = 0.8 gives a visible highlight.
const PresetValue straussValues[] = {{"smoothness", glm::vec3(0.8f)}};
// rs is both the Fresnel R0 and (1 - rs) the weight of the diffuse term, so rs = 1 is black.
const PresetValue ashikhminShirleyValues[] = {{"rs", glm::vec3(0.05f)}};
const Preset blinnPreset{.values = blinnValues, .ambient = std::nullopt};
const Preset cookTorrancePreset{.values = cookTorranceValues, .ambient = std::nullopt};
const Preset straussPreset{.values = straussValues, .ambient = 0.2f};
const Preset ashikhminShirleyPreset{.values = ashikhminShirleyValues, .ambient = std::nullopt};

// The order here is the order of `shadelab models`, of the viewer's keys 1-8, and of ModelId.
// The size follows the entries, so a new model is one more entry and nothing else.
const ModelInfo registry[] = {
    {"constant", "C = rd: one flat colour, no lights", "reflectConstant", "ambientNone",
     constantParams, reflectConstant, ambientNone, false, false, false, keepDefaults},
    {"lambert", "ideal diffuse: rd (N.L)+", "reflectLambert", "ambientStandard", lambertParams,
     reflectLambert, ambientStandard, true, true, false, keepDefaults},
    {"phong", "diffuse + rs ((R.V)+)^h", "reflectPhong", "ambientStandard", phongParams,
     reflectPhong, ambientStandard, true, false, false, keepDefaults},
    {"blinn", "diffuse + rs ((N.H)+)^h (Blinn-Phong)", "reflectBlinn", "ambientStandard",
     phongParams, reflectBlinn, ambientStandard, true, false, false, blinnPreset},
    {"cook-torrance", "microfacet: F D G / (4 N.V), Beckmann or GGX", "reflectCookTorrance",
     "ambientStandard", cookTorranceParams, reflectCookTorrance, ambientStandard, true, true, false,
     cookTorrancePreset},
    {"strauss", "artist-friendly smoothness / metalness / transparency", "reflectStrauss",
     "ambientStrauss", straussParams, reflectStrauss, ambientStrauss, true, false, false,
     straussPreset},
    {"ward", "anisotropic Gaussian lobe (Ward 1992)", "reflectWard", "ambientStandard", wardParams,
     reflectWard, ambientStandard, true, true, true, keepDefaults},
    {"ashikhmin-shirley", "anisotropic Phong with Fresnel (Ashikhmin-Shirley 2000)",
     "reflectAshikhminShirley", "ambientStandard", ashikhminShirleyParams, reflectAshikhminShirley,
     ambientStandard, true, true, true, ashikhminShirleyPreset},
};

} // namespace

std::span<const ModelInfo> models() {
    return registry;
}

const ModelInfo& model(ModelId id) {
    if (id >= std::size(registry)) {
        throw std::out_of_range("no lighting model has id " + std::to_string(id));
    }
    return registry[id];
}

std::optional<ModelId> findModel(std::string_view name) {
    for (std::size_t i = 0; i < std::size(registry); ++i) {
        if (registry[i].name == name) {
            return static_cast<ModelId>(i);
        }
    }
    return std::nullopt;
}

ModelId defaultModel() {
    // Checked when first asked rather than by static_assert: Material is not a literal type
    // since it may carry a model file (lighting/Material.h).
    static const ModelId phong = *findModel("phong");
    if (phong != Material{}.model) {
        throw std::logic_error("registry entry 2 must be phong, Material's default model");
    }
    return phong;
}

Material withPreset(const Material& material) {
    const ModelInfo& info = model(material.model);
    const Material defaults;
    Material out = material;
    // Only what the model reads, so a preset never touches a parameter another model shows.
    for (const std::string_view key : info.parameters) {
        const Parameter* p = findParameter(key);
        if (p == nullptr) {
            throw std::logic_error("model " + std::string(info.name) + " reads " +
                                   std::string(key) + ", which lighting/Parameters.cpp lacks");
        }
        if (key != "rd") {
            setValue(*p, out, valueOf(*p, defaults));
        }
    }
    for (const PresetValue& row : info.preset.values) {
        setValue(*findParameter(row.key), out, row.value);
    }
    return out;
}

std::string_view shadingName(Shading shading) {
    switch (shading) {
    case Shading::Flat:
        return "flat";
    case Shading::Gouraud:
        return "gouraud";
    case Shading::Phong:
        return "phong";
    }
    return "phong";
}

std::vector<std::string> shadingNames() {
    std::vector<std::string> names;
    for (const Shading s : allShadings) {
        names.emplace_back(shadingName(s));
    }
    return names;
}

std::optional<Shading> findShading(std::string_view name) {
    for (Shading s : allShadings) {
        if (shadingName(s) == name) {
            return s;
        }
    }
    return std::nullopt;
}

std::string_view distributionName(Distribution distribution) {
    return distribution == Distribution::Ggx ? "ggx" : "beckmann";
}

std::optional<Distribution> findDistribution(std::string_view name) {
    if (name == "beckmann") {
        return Distribution::Beckmann;
    }
    if (name == "ggx") {
        return Distribution::Ggx;
    }
    return std::nullopt;
}

} // namespace shadelab::lighting
