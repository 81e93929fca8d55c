// SPDX-License-Identifier: MIT
#include "scene/SceneWriter.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

#include <regex>

#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

#include "io/PngFile.h"
#include "lighting/ModelFile.h"
#include "scene/LightTypeNames.h"
#include "scene/MaterialJson.h"
#include "scene/SceneLoader.h"
#include "scene/loader/AssetReader.h"

namespace shadelab::scene {
namespace {

using nlohmann::ordered_json;
using writer::colour;
using writer::material;
using writer::shortest;
using writer::vec;

std::string sourceText(const Scene& scene) {
    if (scene.madeSource) {
        return scene.madeSource->json;
    }
    if (scene.sourceFile) {
        std::ifstream in(*scene.sourceFile, std::ios::binary);
        std::stringstream text;
        text << in.rdbuf();
        if (!in) {
            throw SceneError(scene.sourceFile->string() +
                             ": cannot be read again to save the scene; was it moved?");
        }
        return text.str();
    }
    for (const BuiltinScene& builtin : builtinScenes()) {
        if (builtin.name == scene.name) {
            return std::string(builtin.json);
        }
    }
    throw SceneError("scene '" + scene.name + "' has neither a file nor a built-in source to save");
}

// The fields this build's Light has, written over the file's light of the same index, so a
// key added to lights later (a spot's cone) survives the round trip.
void writeLight(ordered_json& out, const Light& light) {
    // An attached light's file position and direction are in its object's space.
    const bool attached = light.attachedTo >= 0;
    const glm::vec3& position = attached ? light.localPosition : light.position;
    const glm::vec3& direction = attached ? light.localDirection : light.direction;
    out["type"] = std::string(lightTypeName(light.type));
    if (light.type == LightType::Point) {
        out["position"] = vec(position);
        out["attenuation"] = vec(light.attenuation);
        out.erase("direction");
    } else if (light.type == LightType::Directional) {
        out["direction"] = vec(light.direction);
        out.erase("position");
        out.erase("attenuation");
    } else if (light.type == LightType::Spot) {
        // The viewer moves and turns spots too (LightEditor).
        out["position"] = vec(position);
        out["direction"] = vec(direction);
        out["attenuation"] = vec(light.attenuation);
    } else {
        out["attenuation"] = vec(light.attenuation); // a flashlight's place is the camera's
    }
    out["color"] = colour(light.color);
    // Written only when on, so a file without shadows saves as it did before.
    if (light.castsShadows) {
        out["castsShadows"] = true;
    } else {
        out.erase("castsShadows");
    }
}

// The map settings, when the file had them or the viewer changed them from the defaults.
void writeShadowMaps(ordered_json& root, const ShadowMaps& maps) {
    if (!root.contains("shadowMaps") && maps == ShadowMaps{}) {
        return;
    }
    root["shadowMaps"] = {{"size", maps.size},
                          {"filter", maps.filter == ShadowFilter::Hard ? "hard" : "pcf"},
                          {"radius", shortest(maps.radius)}};
}

// The environment light as the scene has it now (the viewer edits its intensity); a scene
// without one, or with it switched off, saves without the key, as before.
void writeEnvironmentLight(ordered_json& root, const std::optional<EnvironmentLight>& light) {
    if (!light || !light->on) {
        root.erase("environmentLight");
        return;
    }
    root["environmentLight"] = {{"intensity", shortest(light->intensity)}};
}

// dump(2) puts every number of a vector on its own line; a scene file is for people to read
// and edit, so [x, y, z] and [w, h] go back on one line, as the shipped scenes write them.
std::string compactNumberArrays(const std::string& json) {
    static const std::regex numbers(R"(\[\s*(-?[0-9][0-9.eE+-]*(?:,\s*-?[0-9][0-9.eE+-]*)*)\s*\])");
    static const std::regex spaces(R"(,\s+)");
    std::string out;
    auto last = json.cbegin();
    for (std::sregex_iterator it(json.begin(), json.end(), numbers), end; it != end; ++it) {
        out.append(last, json.cbegin() + it->position());
        out += "[" + std::regex_replace((*it)[1].str(), spaces, ", ") + "]";
        last = json.cbegin() + it->position() + it->length();
    }
    out.append(last, json.cend());
    return out;
}

// Where a saved path points. A built-in scene's images and models are compiled into the binary, so
// they are written as "builtin:" names (loader/AssetReader.h), never as a path into the source or
// build tree that made the binary; every other relative path is resolved against `base` and
// written relative to the saved file's folder, `savedIn` (so the scene and its files can be
// sent together), or absolute where there is no saved file or no relative path to it.
enum class Images { OnDisk, Builtin };

struct PathBases {
    std::filesystem::path base;
    std::optional<std::filesystem::path> savedIn;
};

void makeAbsolute(ordered_json& path, const PathBases& bases, Images images) {
    if (!path.is_string() || path.get<std::string>().rfind(loader::builtinPrefix, 0) == 0) {
        return;
    }
    const std::filesystem::path file = path.get<std::string>();
    if (!file.is_relative()) {
        return;
    }
    if (images == Images::Builtin) {
        path = std::string(loader::builtinPrefix) + file.lexically_normal().generic_string();
        return;
    }
    const std::filesystem::path absolute = (bases.base / file).lexically_normal();
    const std::filesystem::path relative =
        bases.savedIn ? absolute.lexically_relative(*bases.savedIn) : std::filesystem::path();
    path = relative.empty() ? absolute.string() : relative.generic_string();
}

// Every file the scene names, so the saved file may lie anywhere: each "file" key (an OBJ
// mesh, a texture of a material or an object, the sky's dome) wherever it is, and the six
// faces of a cube-map sky. A built-in scene's OBJ meshes become "builtin:" names too.
void makePathsAbsolute(ordered_json& node, const PathBases& base, Images images) {
    if (node.is_array()) {
        for (ordered_json& element : node) {
            makePathsAbsolute(element, base, images);
        }
        return;
    }
    if (!node.is_object()) {
        return;
    }
    for (auto& [key, value] : node.items()) {
        if (key == "file") {
            makeAbsolute(value, base, images);
        } else if (key == "model" && value.is_string() &&
                   lighting::isModelFileName(value.get<std::string>())) {
            // A model file lies on disk beside the scene, even in a built-in scene's override.
            makeAbsolute(value, base, Images::OnDisk);
        } else if (key == "cubemap" && value.is_object()) {
            for (auto& [face, path] : value.items()) {
                makeAbsolute(path, base, images);
            }
        } else {
            makePathsAbsolute(value, base, images);
        }
    }
}

// Each named material as the scene holds it now (an edit in the viewer, --model or --preset
// may have changed it for every object that names it), written over the file's entry so that
// a key this writer does not know (a texture) stays.
void writeNamedMaterials(ordered_json& root, const Scene& scene,
                         const std::filesystem::path& base) {
    for (const MaterialId id : scene.materials.namedIds()) {
        const std::string& name = scene.materials.name(id);
        if (!root.contains("materials") || !root["materials"].contains(name)) {
            continue;
        }
        const lighting::Material& current = scene.materials[id].params;
        const ordered_json fields = material(current, base);
        writer::dropOtherModelsKeys(root["materials"][name], current);
        for (const auto& [key, value] : fields.items()) {
            root["materials"][name][key] = value;
        }
    }
}

void writeCastsShadows(ordered_json& object, const Object& drawn) {
    if (drawn.castsShadows) {
        object.erase("castsShadows");
    } else {
        object["castsShadows"] = false;
    }
}

// Pointers to every object of `list` and its children, depth first: the loader's numbering.
void flattenObjects(ordered_json& list, std::vector<ordered_json*>& out) {
    if (!list.is_array()) {
        return;
    }
    for (ordered_json& object : list) {
        out.push_back(&object);
        if (object.is_object() && object.contains("children")) {
            flattenObjects(object["children"], out);
        }
    }
}

// The viewer gizmo's Placement as ordinary steps around the file's own: the turn about the
// pivot and the move before them, the scale after them (scene/Placement.h), so the loader
// reads back the same matrix.
void writePlacement(ordered_json& object, const Placement& placement) {
    if (placement.isIdentity()) {
        return;
    }
    ordered_json steps = ordered_json::array();
    if (placement.turns()) {
        const glm::vec3 axis = glm::axis(placement.rotation);
        const float degrees = glm::degrees(glm::angle(placement.rotation));
        steps.push_back({{"translate", vec(placement.pivot + placement.offset)}});
        steps.push_back({{"rotate", {{"axis", vec(axis)}, {"degrees", shortest(degrees)}}}});
        steps.push_back({{"translate", vec(glm::vec3(0.0f) - placement.pivot)}}); // no -0
    } else if (placement.offset != glm::vec3(0.0f)) {
        steps.push_back({{"translate", vec(placement.offset)}});
    }
    if (object.contains("transform") && object["transform"].is_array()) {
        for (const ordered_json& step : object["transform"]) {
            steps.push_back(step);
        }
    }
    if (placement.scale != glm::vec3(1.0f)) {
        steps.push_back({{"scale", vec(placement.scale)}});
    }
    object["transform"] = steps;
}

} // namespace

std::string sceneToJson(const Scene& scene, std::optional<ImageSize> size,
                        const std::optional<std::filesystem::path>& builtinFolder,
                        const std::optional<std::filesystem::path>& savedFile) {
    ordered_json root = ordered_json::parse(sourceText(scene));
    const std::filesystem::path base =
        scene.madeSource   ? std::filesystem::absolute(scene.madeSource->folder)
        : scene.sourceFile ? std::filesystem::absolute(*scene.sourceFile).parent_path()
        : builtinFolder    ? std::filesystem::absolute(*builtinFolder)
                           : std::filesystem::current_path();
    root["format"] = 1;
    // A saved scene is named after its file, so `render` of it writes its own picture and not
    // over the picture of the scene it came from.
    root["name"] = savedFile ? savedFile->stem().string() : scene.name;
    if (size) {
        root["size"] = {size->width, size->height};
    }
    root["ambient"] = colour(scene.lights.ambient());

    const CameraDesc& camera = scene.camera.desc();
    ordered_json& cameraJson = root["camera"];
    cameraJson["eye"] = vec(camera.eye);
    cameraJson["target"] = vec(camera.target);
    cameraJson["up"] = vec(camera.up);
    cameraJson["fovY"] = shortest(camera.fovYDegrees);
    cameraJson["near"] = shortest(camera.near);
    cameraJson["far"] = shortest(camera.far);

    const std::vector<Light> lights(scene.lights.lights().begin(),
                                    scene.lights.lights().end() -
                                        static_cast<std::ptrdiff_t>(scene.modelLights));
    ordered_json lightsJson = root.contains("lights") ? root["lights"] : ordered_json::array();
    while (lightsJson.size() > lights.size()) {
        lightsJson.erase(lightsJson.size() - 1);
    }
    for (std::size_t i = 0; i < lights.size(); ++i) {
        if (i == lightsJson.size()) {
            lightsJson.push_back(ordered_json::object());
        }
        writeLight(lightsJson[i], lights[i]);
    }
    root["lights"] = lightsJson;

    writeNamedMaterials(root, scene, base);
    // The file's objects depth first, as the loader numbered them, less the parts it made
    // from model files (Object::filePart), which the file does not list.
    std::vector<ordered_json*> fileObjects;
    flattenObjects(root["objects"], fileObjects);
    std::vector<std::size_t> listed;
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        if (!scene.objects[i].filePart) {
            listed.push_back(i);
        }
    }
    if (fileObjects.size() != listed.size()) {
        throw SceneError("the scene's source no longer has its " + std::to_string(listed.size()) +
                         " objects; reload it (F5) before saving");
    }
    for (std::size_t k = 0; k < listed.size(); ++k) {
        ordered_json& object = *fileObjects[k];
        const Object& drawn = scene.objects[listed[k]];
        writePlacement(object, drawn.placement);
        // A group has no material; a model drawn with its file's materials has none in the
        // scene file either, and keeps taking them from its file.
        if (!object.contains("mesh") || !object.contains("material")) {
            continue;
        }
        // The object names a material exactly when it holds a named entry of the table.
        if (scene.materials.isNamed(drawn.material)) {
            object["material"] = scene.materials.name(drawn.material);
            writeCastsShadows(object, drawn);
            continue;
        }
        const lighting::Material& current = scene.materialOf(drawn);
        // Written over the material as the file had it (inline, or the named one it used), so a
        // key this writer does not know (a texture) stays with the object.
        ordered_json written = ordered_json::object();
        const ordered_json& before = object["material"];
        if (before.is_object()) {
            written = before;
        } else if (before.is_string() && root.contains("materials") &&
                   root["materials"].contains(before.get<std::string>())) {
            written = root["materials"][before.get<std::string>()];
        }
        const ordered_json fields = material(current, base);
        writer::dropOtherModelsKeys(written, current);
        for (const auto& [key, value] : fields.items()) {
            written[key] = value;
        }
        object["material"] = written;
        writeCastsShadows(object, drawn);
    }
    writeShadowMaps(root, scene.shadowMaps);
    writeEnvironmentLight(root, scene.environmentLight);
    PathBases bases{base, std::nullopt};
    if (savedFile) {
        bases.savedIn = std::filesystem::absolute(*savedFile).parent_path().lexically_normal();
    }
    makePathsAbsolute(root, bases,
                      scene.sourceFile || scene.madeSource ? Images::OnDisk : Images::Builtin);
    return compactNumberArrays(root.dump(2)) + "\n";
}

void writeSceneFile(const Scene& scene, const std::filesystem::path& file,
                    std::optional<ImageSize> size) {
    io::writeFileAtomically(file, sceneToJson(scene, size, std::nullopt, file));
}

} // namespace shadelab::scene
