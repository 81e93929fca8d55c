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

// Presets, chosen by eye on the compare sphere and four-spheres (docs/lighting.md, "Presets").
// A model whose defaults already look like the model keeps them.
const Preset keepDefaults{};
// Blinn's (N.H)^h is wider than Phong's (R.V)^h for the same h; about 4h gives the same spot.
const Preset blinnPreset{.material = {.h = 128.0f}, .ambient = std::nullopt};
// At m = 0.3 the Beckmann lobe spreads F0 = 0.04 so thin that the highlight adds ~20/255.
const Preset cookTorrancePreset{.material = {.roughness = 0.1f}, .ambient = std::nullopt};
// Ia = 1 lights the shadow side as brightly as the lit one; s = 0.8 gives a visible highlight.
const Preset straussPreset{.material = {.smoothness = 0.8f}, .ambient = 0.2f};
// rs is both the Fresnel R0 and (1 - rs) the weight of the diffuse term, so rs = 1 is black.
const Preset ashikhminShirleyPreset{.material = {.rs = glm::vec3(0.05f)}, .ambient = std::nullopt};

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
    static_assert(Material{}.model == 2, "Material's default model must be registry entry 2");
    static const ModelId phong = *findModel("phong");
    if (phong != Material{}.model) {
        throw std::logic_error("registry entry 2 must be phong, Material's default model");
    }
    return phong;
}

Material withPreset(const Material& material) {
    const ModelInfo& info = model(material.model);
    const Material& preset = info.preset.material;
    Material out = material;
    // Keyed by the scene-file names of the registry entry, so a model's preset can only touch
    // what that model reads, and a new parameter needs a line here as in the loader.
    for (const std::string_view key : info.parameters) {
        if (key == "ra") {
            out.ra = preset.ra;
        } else if (key == "rs") {
            out.rs = preset.rs;
        } else if (key == "h") {
            out.h = preset.h;
        } else if (key == "roughness") {
            out.roughness = preset.roughness;
        } else if (key == "f0") {
            out.f0 = preset.f0;
        } else if (key == "distribution") {
            out.distribution = preset.distribution;
        } else if (key == "smoothness") {
            out.smoothness = preset.smoothness;
        } else if (key == "metalness") {
            out.metalness = preset.metalness;
        } else if (key == "transparency") {
            out.transparency = preset.transparency;
        } else if (key == "alphaX") {
            out.alphaX = preset.alphaX;
        } else if (key == "alphaY") {
            out.alphaY = preset.alphaY;
        } else if (key == "nu") {
            out.nu = preset.nu;
        } else if (key == "nv") {
            out.nv = preset.nv;
        } else if (key != "rd") {
            throw std::logic_error("withPreset: parameter " + std::string(key) + " is not known");
        }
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
