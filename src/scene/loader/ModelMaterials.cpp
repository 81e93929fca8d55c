// SPDX-License-Identifier: MIT
// Reading an OBJ model's material libraries and mapping their materials (see ModelMaterials.h).

#include "scene/loader/ModelMaterials.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <functional>
#include <optional>
#include <stdexcept>

#include "geometry/RegularFile.h"
#include "geometry/TextLines.h"
#include "lighting/Parameters.h"
#include "lighting/Registry.h"
#include "scene/SceneLoader.h"
#include "scene/Text.h"
#include "scene/loader/Messages.h"
#include "scene/loader/ModelFiles.h"

namespace shadelab::scene::loader {
namespace {

using Reason = geometry::FileReadError::Reason;

std::string nameInQuotes(const std::string& text) {
    return inQuotes(printableWord(text));
}

std::string number(float value) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", static_cast<double>(value));
    return text;
}

// An MTL statement and the parameter row (lighting/Parameters.h) it sets, by key: so a value
// is checked against the row's range.
struct MtlRow {
    const char* statement;
    const char* parameter;
    std::optional<glm::vec3> value;
};

std::array<MtlRow, 5> rowsOf(const geometry::MtlMaterial& m) {
    const auto grey = [](const std::optional<float>& v) {
        return v ? std::optional<glm::vec3>(glm::vec3(*v)) : std::nullopt;
    };
    return {{{"Kd", "rd", m.kd},
             {"Ka", "ra", m.ka},
             {"Ks", "rs", m.ks},
             {"Ns", "h", grey(m.ns)},
             {"d", "opacity", grey(m.opacity)}}};
}

} // namespace

void ModelMaterials::warnOnce(const std::string& line) {
    if (std::find(warnings_.begin(), warnings_.end(), line) == warnings_.end()) {
        warnings_.push_back(line);
    }
}

void ModelMaterials::readLibrary(const Validator& check, const Node& fileNode,
                                 const FileModel& model, const geometry::ObjLibrary& library,
                                 TextureReader& textures,
                                 std::map<std::string, FileMaterial>& out) {
    const std::string where = "mesh file " + model.shownName + ", line " +
                              std::to_string(library.line) + ": material library " +
                              nameInQuotes(library.file);
    // Blender writes "mtllib my model.mtl" for a name with a space; older tools list several
    // libraries on one line. The whole name is tried first, then each word.
    std::vector<std::string> candidates{library.file};
    for (const std::string_view word : geometry::lineWords(library.file)) {
        if (word != library.file) {
            candidates.emplace_back(word);
        }
    }
    bool found = false;
    for (const std::string& candidate : candidates) {
        if (found && candidate == library.file) {
            break;
        }
        ModelFile file;
        try {
            file =
                readModelFile(model.folder, model.embedded, candidate, geometry::maxMtlFileBytes);
        } catch (const geometry::FileReadError& error) {
            if (error.reason() == Reason::NotFound) {
                continue;
            }
            check.fail(fileNode, where + " " + error.what());
        }
        found = true;
        std::vector<geometry::MtlMaterial> materials;
        try {
            materials = geometry::parseMtl(std::string(file.bytes.begin(), file.bytes.end()));
        } catch (const std::runtime_error& error) {
            check.fail(fileNode, where + ": " + escapeControls(error.what()) +
                                     "; check that it is a valid Wavefront MTL file");
        }
        for (geometry::MtlMaterial& mtl : materials) {
            if (out.contains(mtl.name)) {
                continue;
            }
            if (!mtl.unusedMaps.empty()) {
                std::string maps;
                for (const std::string& map : mtl.unusedMaps) {
                    maps += (maps.empty() ? "" : ", ") + printableWord(map);
                }
                warnOnce(where + ": material " + nameInQuotes(mtl.name) + " has " + maps +
                         ", which shadelab does not draw yet; the part is drawn without them");
            }
            const std::function<void(const std::string&)> warn = [this](const std::string& line) {
                warnOnce(line);
            };
            FileMaps maps = readModelMaps({check, fileNode, model, candidate, textures, warn}, mtl);
            std::string name = mtl.name;
            out.emplace(std::move(name), FileMaterial{std::move(mtl), std::move(maps), candidate});
        }
        if (candidate == library.file) {
            break; // the whole name was the file
        }
    }
    if (!found) {
        warnOnce(where + " is not in the model's folder; its parts keep the object's material");
    }
}

const std::map<std::string, FileMaterial>& ModelMaterials::read(const Validator& check,
                                                                const Node& fileNode,
                                                                const FileModel& model,
                                                                TextureReader& textures) {
    if (const auto it = byModel_.find(model.key); it != byModel_.end()) {
        return it->second;
    }
    std::map<std::string, FileMaterial> materials;
    for (const geometry::ObjLibrary& library : model.libraries) {
        readLibrary(check, fileNode, model, library, textures, materials);
    }
    return byModel_.emplace(model.key, std::move(materials)).first->second;
}

SurfaceMaterial ModelMaterials::apply(const Validator& check, const Node& fileNode,
                                      const FileMaterial& file, const SurfaceMaterial& base) {
    const geometry::MtlMaterial& mtl = file.mtl;
    const std::string where = "material library " + nameInQuotes(file.library) + ", material " +
                              nameInQuotes(mtl.name) + " (line " + std::to_string(mtl.line) + ")";
    // The file's maps replace the object's maps of their kinds; the others are kept.
    SurfaceMaterial out{base.params, file.maps.texture, base.maps};
    out.texture.uvScale = base.texture.uvScale;
    for (auto [from, to] : {std::pair{&file.maps.maps.normal, &out.maps.normal},
                            std::pair{&file.maps.maps.specular, &out.maps.specular},
                            std::pair{&file.maps.maps.roughness, &out.maps.roughness}}) {
        if (*from) {
            *to = *from;
        }
    }
    if (file.maps.maps.normal) {
        out.params.normalStrength = file.maps.normalStrength.value_or(1.0f);
    }
    for (const MtlRow& row : rowsOf(mtl)) {
        if (!row.value) {
            continue;
        }
        const lighting::Parameter* p = lighting::findParameter(row.parameter);
        const int channels = p->kind == lighting::ParameterKind::Colour ? 3 : 1;
        for (int c = 0; c < channels; ++c) {
            if (!p->valid.contains((*row.value)[c])) {
                check.fail(fileNode, where + ": '" + row.statement + "' " +
                                         number((*row.value)[c]) + " is out of range for " +
                                         std::string(p->key) + ", which must be " +
                                         p->valid.describe(p->kind) + "; fix the .mtl file");
            }
        }
        lighting::setValue(*p, out.params, *row.value);
    }
    // A `d` (or `Tr`) below 1, or a map_d, asks for a see-through part: it is blended over
    // what is behind (docs/lighting.md, "Transparency"), or cut out where the object's own
    // material asks for a mask; d 1 without map_d keeps the scene material's alpha mode.
    if ((mtl.opacity && *mtl.opacity < 1.0f) || file.maps.alphaMap) {
        if (out.params.alphaMode != lighting::AlphaMode::Mask) {
            out.params.alphaMode = lighting::AlphaMode::Blend;
        }
    }
    // illum 0 is "colour on, ambient off" and 1 "diffuse only"; 2 and above keep the model.
    if (mtl.illum == 0 || mtl.illum == 1) {
        out.params.model = *lighting::findModel(mtl.illum == 0 ? "constant" : "lambert");
    }
    // Kd multiplies map_Kd, as in every renderer; without a Kd the image shows as it is.
    if (file.maps.colourImage && !mtl.kd) {
        out.params.rd = glm::vec3(1.0f);
    }
    return out;
}

} // namespace shadelab::scene::loader
