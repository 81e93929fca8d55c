// Reading a material object (see MaterialReader.h).

#include "scene/loader/MaterialReader.h"

#include <algorithm>
#include <array>
#include <string_view>

#include "lighting/Registry.h"

namespace shadelab::scene::loader {
namespace {

// Where each parameter of the lighting models goes in a Material, and its valid range.
struct ParamSpec {
    enum class Kind { Color, Scalar, Distribution };
    std::string_view key;
    Kind kind;
    double min;
    bool minExclusive;
    double max; // inclusive; infinity for none
    glm::vec3 lighting::Material::*color = nullptr;
    float lighting::Material::*scalar = nullptr;
};

using M = lighting::Material;
using K = ParamSpec::Kind;
const std::array<ParamSpec, 14> parameterSpecs{{
    {"ra", K::Color, 0, false, unbounded, &M::ra, nullptr},
    {"rd", K::Color, 0, false, unbounded, &M::rd, nullptr},
    {"rs", K::Color, 0, false, unbounded, &M::rs, nullptr},
    {"h", K::Scalar, 0, false, unbounded, nullptr, &M::h},
    {"roughness", K::Scalar, 0, true, 1, nullptr, &M::roughness},
    {"f0", K::Color, 0, false, 1, &M::f0, nullptr},
    {"distribution", K::Distribution, 0, false, 0, nullptr, nullptr},
    {"smoothness", K::Scalar, 0, false, 1, nullptr, &M::smoothness},
    {"metalness", K::Scalar, 0, false, 1, nullptr, &M::metalness},
    {"transparency", K::Scalar, 0, false, 1, nullptr, &M::transparency},
    {"alphaX", K::Scalar, 0, true, unbounded, nullptr, &M::alphaX},
    {"alphaY", K::Scalar, 0, true, unbounded, nullptr, &M::alphaY},
    {"nu", K::Scalar, 0, false, unbounded, nullptr, &M::nu},
    {"nv", K::Scalar, 0, false, unbounded, nullptr, &M::nv},
}};

const ParamSpec* findParameter(std::string_view key) {
    for (const ParamSpec& spec : parameterSpecs) {
        if (spec.key == key) {
            return &spec;
        }
    }
    return nullptr;
}

// The keys a material may have: model, shading and every parameter of every model.
const std::vector<std::string>& materialKeys() {
    static const std::vector<std::string> keys = [] {
        std::vector<std::string> list{"model", "shading", "texture", "uvScale"};
        for (const lighting::ModelInfo& info : lighting::models()) {
            for (std::string_view parameter : info.parameters) {
                if (std::find(list.begin(), list.end(), parameter) == list.end()) {
                    list.emplace_back(parameter);
                }
            }
        }
        return list;
    }();
    return keys;
}

} // namespace

SurfaceMaterial readMaterial(const Validator& check, const Node& node, TextureReader& textures) {
    check.requireObject(node, "a material object, e.g. {\"model\": \"phong\", \"rd\": 0.8}, or the "
                              "name of a material");
    check.checkKeys(node, materialKeys(), " in a material");
    lighting::Material material;
    material.model = lighting::defaultModel();
    if (check.has(node, "model")) {
        std::vector<std::pair<std::string, lighting::ModelId>> options;
        const auto all = lighting::models();
        for (std::size_t i = 0; i < all.size(); ++i) {
            options.emplace_back(std::string(all[i].name), static_cast<lighting::ModelId>(i));
        }
        material.model = check.choice(check.member(node, "model"), options, "model");
    }
    if (check.has(node, "shading")) {
        std::vector<std::pair<std::string, lighting::Shading>> options;
        for (lighting::Shading s : lighting::allShadings) {
            options.emplace_back(std::string(lighting::shadingName(s)), s);
        }
        material.shading = check.choice(check.member(node, "shading"), options, "shading");
    }
    for (const auto& item : node.value.items()) {
        if (item.key() == "model" || item.key() == "shading" || item.key() == "texture" ||
            item.key() == "uvScale") {
            continue;
        }
        const ParamSpec* spec = findParameter(item.key());
        const Node value = check.member(node, item.key());
        if (spec == nullptr) {
            check.fail(value, "no lighting model parameter of this name is known to the loader; "
                              "this is a bug in shadelab");
        }
        switch (spec->kind) {
        case K::Color:
            material.*(spec->color) = check.color(value, spec->min, spec->max);
            break;
        case K::Scalar:
            material.*(spec->scalar) =
                check.ranged(value, spec->min, spec->minExclusive, spec->max);
            break;
        case K::Distribution: {
            std::vector<std::pair<std::string, lighting::Distribution>> options{
                {"beckmann", lighting::Distribution::Beckmann},
                {"ggx", lighting::Distribution::Ggx}};
            material.distribution = check.choice(value, options, "distribution");
            break;
        }
        }
    }
    SurfaceMaterial surface{material, {}};
    if (check.has(node, "texture")) {
        surface.texture.texture = textures.readTexture(check, check.member(node, "texture"));
        // SCENE_FORMAT.md: a textured material's rd defaults to 1, so the texture shows as it is.
        if (!check.has(node, "rd")) {
            surface.params.rd = glm::vec3(1.0f);
        }
    }
    if (check.has(node, "uvScale")) {
        surface.texture.uvScale = textures.readUvScale(check, check.member(node, "uvScale"));
    }
    return surface;
}

} // namespace shadelab::scene::loader
