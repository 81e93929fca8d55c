#include "lighting/Registry.h"

#include <array>
#include <stdexcept>
#include <string>

#include "lighting/Models.h"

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

// The order here is the order of `shadelab models`, of the viewer's keys 1-8, and of ModelId.
// The size follows the entries, so a new model is one more entry and nothing else.
const ModelInfo registry[] = {
    {"constant", "C = rd: one flat colour, no lights", "reflectConstant", "ambientNone",
     constantParams, reflectConstant, ambientNone, false, false, false},
    {"lambert", "ideal diffuse: rd (N.L)+", "reflectLambert", "ambientStandard", lambertParams,
     reflectLambert, ambientStandard, true, true, false},
    {"phong", "diffuse + rs ((R.V)+)^h", "reflectPhong", "ambientStandard", phongParams,
     reflectPhong, ambientStandard, true, false, false},
    {"blinn", "diffuse + rs ((N.H)+)^h (Blinn-Phong)", "reflectBlinn", "ambientStandard",
     phongParams, reflectBlinn, ambientStandard, true, false, false},
    {"cook-torrance", "microfacet: F D G / (4 N.V), Beckmann or GGX", "reflectCookTorrance",
     "ambientStandard", cookTorranceParams, reflectCookTorrance, ambientStandard, true, true,
     false},
    {"strauss", "artist-friendly smoothness / metalness / transparency", "reflectStrauss",
     "ambientStrauss", straussParams, reflectStrauss, ambientStrauss, true, false, false},
    {"ward", "anisotropic Gaussian lobe (Ward 1992)", "reflectWard", "ambientStandard", wardParams,
     reflectWard, ambientStandard, true, true, true},
    {"ashikhmin-shirley", "anisotropic Phong with Fresnel (Ashikhmin-Shirley 2000)",
     "reflectAshikhminShirley", "ambientStandard", ashikhminShirleyParams, reflectAshikhminShirley,
     ambientStandard, true, true, true},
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
    static_assert(Material{}.model == 2, "Material's default model must be registry entry 2");
    static const ModelId phong = *findModel("phong");
    if (phong != Material{}.model) {
        throw std::logic_error("registry entry 2 must be phong, Material's default model");
    }
    return phong;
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
