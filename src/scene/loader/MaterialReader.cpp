// SPDX-License-Identifier: MIT
// Reading a material object (see MaterialReader.h).

#include "scene/loader/MaterialReader.h"

#include <algorithm>
#include <array>
#include <string_view>

#include "lighting/Parameters.h"
#include "lighting/Registry.h"

namespace shadelab::scene::loader {
namespace {

// The maps a material may have beside its texture (scene/Texture.h, SurfaceMaps).
struct MapKey {
    const char* key;
    SurfaceTexture SurfaceMaps::*map;
};
const std::vector<MapKey>& mapKeys() {
    static const std::vector<MapKey> keys{{"normalMap", &SurfaceMaps::normal},
                                          {"specularMap", &SurfaceMaps::specular},
                                          {"roughnessMap", &SurfaceMaps::roughness},
                                          {"emissiveMap", &SurfaceMaps::emissive},
                                          {"occlusionMap", &SurfaceMaps::occlusion}};
    return keys;
}

bool isMapKey(const std::string& key) {
    for (const MapKey& map : mapKeys()) {
        if (key == map.key) {
            return true;
        }
    }
    return false;
}

// The keys a material may have: model, shading, the texture's and every parameter's.
const std::vector<std::string>& materialKeys() {
    static const std::vector<std::string> keys = [] {
        std::vector<std::string> list{"model", "shading", "texture", "uvScale"};
        for (const MapKey& map : mapKeys()) {
            list.emplace_back(map.key);
        }
        for (const lighting::Parameter& p : lighting::parameters()) {
            list.emplace_back(p.key);
        }
        return list;
    }();
    return keys;
}

// One parameter's value, checked against its row's kind and valid range.
void readParameter(const Validator& check, const lighting::Parameter& p, const Node& value,
                   lighting::Material& material) {
    switch (p.kind) {
    case lighting::ParameterKind::Colour:
        lighting::setValue(p, material, check.color(value, p.valid.min, p.valid.max));
        break;
    case lighting::ParameterKind::Scalar:
        lighting::setValue(
            p, material,
            glm::vec3(check.ranged(value, p.valid.min, p.valid.minExclusive, p.valid.max)));
        break;
    case lighting::ParameterKind::Choice: {
        std::vector<std::pair<std::string, int>> options;
        for (const std::string_view name : p.choices) {
            options.emplace_back(std::string(name), static_cast<int>(options.size()));
        }
        const int index = check.choice(value, options, std::string(p.key));
        lighting::setValue(p, material, glm::vec3(static_cast<float>(index)));
        break;
    }
    }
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
            item.key() == "uvScale" || isMapKey(item.key())) {
            continue;
        }
        const lighting::Parameter* p = lighting::findParameter(item.key());
        const Node value = check.member(node, item.key());
        if (p == nullptr) {
            check.fail(value, "no lighting model parameter of this name is known to the loader; "
                              "this is a bug in shadelab");
        }
        readParameter(check, *p, value, material);
    }
    SurfaceMaterial surface{material, {}, {}};
    if (check.has(node, "texture")) {
        surface.texture = textures.readTexture(check, check.member(node, "texture"));
        // SCENE_FORMAT.md: a textured material's rd defaults to 1, so the texture shows as it is.
        if (!check.has(node, "rd")) {
            surface.params.rd = glm::vec3(1.0f);
        }
    }
    for (const MapKey& map : mapKeys()) {
        if (check.has(node, map.key)) {
            surface.maps.*map.map = textures.readTexture(check, check.member(node, map.key));
        }
    }
    // As rd for a texture: with an emissiveMap, emissive defaults to 1, so the map shows as it is.
    if (surface.maps.emissive && !check.has(node, "emissive")) {
        surface.params.emissive = glm::vec3(1.0f);
    }
    if (check.has(node, "uvScale")) {
        // One uv scale for the texture and every map, so they stay in register.
        const glm::vec2 scale = textures.readUvScale(check, check.member(node, "uvScale"));
        surface.texture.uvScale = scale;
        for (const MapKey& map : mapKeys()) {
            (surface.maps.*map.map).uvScale = scale;
        }
    }
    return surface;
}

} // namespace shadelab::scene::loader
