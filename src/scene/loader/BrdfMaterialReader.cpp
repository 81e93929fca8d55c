// SPDX-License-Identifier: MIT
// A material whose model is a model file (docs/scene-format.md, "Model files"): the keys are
// the file's declared parameters, each checked against its type and range, beside the keys
// that every material takes.
#include <string>
#include <vector>

#include "scene/loader/MaterialReader.h"

namespace shadelab::scene::loader {
namespace {

glm::vec3 readFileValue(const Validator& check, const lighting::ModelParameter& p,
                        const Node& value) {
    switch (p.type) {
    case lighting::ModelParameterType::Bool:
        if (value.value.is_number()) {
            // BRDF Explorer writes a bool's default as 0 or 1; the scene may too.
            return glm::vec3(static_cast<float>(check.integer(value, 0, 1)));
        }
        return glm::vec3(check.boolean(value) ? 1.0f : 0.0f);
    case lighting::ModelParameterType::Colour:
        return check.color(value, 0.0, 1.0);
    case lighting::ModelParameterType::Float:
        break;
    }
    return glm::vec3(check.ranged(value, p.min, false, p.max));
}

} // namespace

SurfaceMaterial readBrdfMaterial(const Validator& check, const Node& node,
                                 std::shared_ptr<const lighting::ModelFile> file,
                                 TextureReader& textures) {
    std::vector<std::string> allowed = keysOfEveryModel();
    for (const lighting::ModelParameter& p : file->parameters) {
        allowed.push_back(p.name);
    }
    check.checkKeys(node, allowed, " in a material of " + file->fileName);
    lighting::Material material;
    const lighting::ModelFile& declared = *file;
    lighting::useModelFile(material, std::move(file));
    if (check.has(node, "shading")) {
        material.shading = readShading(check, check.member(node, "shading"));
    }
    for (const auto& item : node.value.items()) {
        const Node value = check.member(node, item.key());
        if (const std::optional<std::size_t> index = declared.indexOf(item.key())) {
            lighting::setModelFileValue(material, *index,
                                        readFileValue(check, declared.parameters[*index], value));
        } else if (const lighting::Parameter* row = lighting::findParameter(item.key());
                   row != nullptr && lighting::isSurfaceParameter(*row)) {
            readParameter(check, *row, value, material);
        }
    }
    SurfaceMaterial surface{material, {}, {}};
    readSurfaceTextures(check, node, textures, surface);
    // As for a built-in: a textured material's rd is 1 unless given, so the texture shows.
    const std::optional<std::size_t> rd = declared.indexOf("rd");
    if (surface.texture && rd && lighting::isTexturedColour(declared.parameters[*rd]) &&
        !check.has(node, "rd")) {
        lighting::setModelFileValue(surface.params, *rd, glm::vec3(1.0f));
    }
    return surface;
}

} // namespace shadelab::scene::loader
