// SPDX-License-Identifier: MIT
// The scene-file loader, format 1 (docs/scene-format.md): the public entry points and the
// top level of the file. The work is in loader/, in two stages:
//  1. PositionedJson: one SAX pass over the text builds the document and, for every JSON path
//     (e.g. "objects[2].material.h"), records the byte offset where its value and its key start.
//     Syntax errors and duplicate keys are reported here, with the path being parsed.
//  2. Validator and the section readers (camera, lights, materials, meshes, transforms) walk the
//     document, convert it into a Scene and report every violation of the format as
//     FILE:LINE:COLUMN: PATH: problem; hint, with the position from stage 1.

#include "scene/SceneLoader.h"

#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "geometry/RegularFile.h"
#include "scene/Text.h"
#include "scene/loader/CameraReader.h"
#include "scene/loader/LightReader.h"
#include "scene/loader/MaterialReader.h"
#include "scene/loader/MeshReader.h"
#include "scene/loader/Messages.h"
#include "scene/loader/ObjectReader.h"
#include "scene/loader/PositionedJson.h"
#include "scene/loader/ShadowReader.h"
#include "scene/loader/TextureReader.h"
#include "scene/loader/TransformReader.h"
#include "scene/loader/Validator.h"

namespace shadelab::scene {
namespace {

using loader::AssetReader;
using loader::AssetSource;
using loader::formatNumber;
using loader::inQuotes;
using loader::MeshReader;
using loader::Node;
using loader::Readers;
using loader::suggestion;
using loader::TextureReader;
using loader::unbounded;
using loader::Validator;

// A scene without "name" is called after its file's stem (a built-in scene's label is the
// path of the file it was embedded from).
std::string defaultName(const std::string& label) {
    std::string stem = std::filesystem::path(label).stem().string();
    return stem.empty() ? "scene" : stem;
}

void readFormat(const Validator& check, const Node& root) {
    if (!check.has(root, "format")) {
        return;
    }
    const Node node = check.member(root, "format");
    if (!node.value.is_number()) {
        check.wrongType(node, "the format revision 1");
    }
    const double revision = node.value.get<double>();
    if (revision != 1.0) {
        check.fail(node, "unsupported format revision " + formatNumber(revision) +
                             "; this version of shadelab reads format 1, so write \"format\": 1");
    }
}

// Resolves every light's "attachedTo" to the index of the object it names, once the objects
// are read (lights come first in the file, objects may come later).
void attachLights(const Validator& check, const Node& list, const std::vector<Object>& objects,
                  LightsState& lights) {
    std::vector<std::string> names;
    for (const Object& object : objects) {
        if (!object.name.empty()) {
            names.push_back(object.name);
        }
    }
    for (std::size_t i = 0; i < lights.lights.size(); ++i) {
        const Node light = check.element(list, i);
        if (!check.has(light, "attachedTo")) {
            continue;
        }
        const Node nameNode = check.member(light, "attachedTo");
        const std::string name = nameNode.value.get<std::string>();
        int index = -1;
        for (std::size_t o = 0; o < objects.size() && index < 0; ++o) {
            if (!name.empty() && objects[o].name == name) {
                index = static_cast<int>(o);
            }
        }
        if (index < 0) {
            if (names.empty()) {
                check.fail(nameNode, "unknown object " + inQuotes(name) +
                                         "; no object has a name: give the carrier a \"name\"");
            }
            check.fail(nameNode, "unknown object " + inQuotes(name) + "; " +
                                     suggestion(name, names, "the named objects"));
        }
        lights.lights[i].attachedTo = index;
    }
}

// Converts the parsed document into a Scene, checking every rule of the format.
Scene readScene(const Validator& check, Readers& readers, const Node& root,
                const std::string& fileLabel) {
    if (!root.value.is_object()) {
        check.wrongType(root, "a JSON object { ... } at the top level of the scene file");
    }
    readFormat(check, root);
    check.checkKeys(root,
                    {"format", "name", "description", "size", "background", "colorSpace", "ambient",
                     "camera", "lights", "materials", "objects", "sky", "shadowMaps",
                     "environmentLight"},
                    " at the top level");

    Scene scene;
    scene.name = defaultName(fileLabel);
    if (check.has(root, "name")) {
        const Node nameNode = check.member(root, "name");
        scene.name = check.string(nameNode);
        if (scene.name.empty()) {
            check.fail(nameNode, "must not be empty; leave \"name\" out to use the file's name");
        }
    }
    if (check.has(root, "description")) {
        scene.description = check.string(check.member(root, "description"));
    }
    if (check.has(root, "size")) {
        const Node size = check.member(root, "size");
        if (!size.value.is_array() || size.value.size() != 2) {
            check.wrongType(size, "an array of 2 integers [width, height]");
        }
        scene.size.width =
            static_cast<int>(check.integer(check.element(size, 0), 1, maxImageDimension));
        scene.size.height =
            static_cast<int>(check.integer(check.element(size, 1), 1, maxImageDimension));
    }
    if (check.has(root, "background")) {
        scene.background = check.color(check.member(root, "background"), 0.0, 1.0);
    }
    if (check.has(root, "colorSpace")) {
        scene.colorSpace = check.choice<ColorSpace>(
            check.member(root, "colorSpace"),
            {{"linear", ColorSpace::Linear}, {"srgb", ColorSpace::Srgb}}, "colour space");
    }
    LightsState lights;
    if (check.has(root, "ambient")) {
        lights.ambient = check.color(check.member(root, "ambient"), 0.0, unbounded);
    }
    readCamera(check,
               check.require(root, "camera",
                             "add \"camera\": {\"eye\": [x, y, z], \"target\": [x, y, z]}"),
               scene);
    if (check.has(root, "lights")) {
        const Node list = check.member(root, "lights");
        check.requireArray(list, "a list of lights");
        check.charge(list, Resource::Lights, list.value.size());
        for (std::size_t i = 0; i < list.value.size(); ++i) {
            lights.lights.push_back(readLight(check, check.element(list, i)));
        }
        loader::checkShadowLightCount(check, list, lights.lights);
    }
    if (check.has(root, "shadowMaps")) {
        scene.shadowMaps = loader::readShadowMaps(check, check.member(root, "shadowMaps"));
    }
    if (check.has(root, "materials")) {
        const Node materials = check.member(root, "materials");
        check.requireObject(materials,
                            "an object of named materials, e.g. {\"blue\": {\"rd\": [0, 0, 1]}}");
        for (const auto& item : materials.value.items()) {
            scene.materials.add(
                readMaterial(check, check.member(materials, item.key()), readers.textures),
                item.key());
        }
    }
    const Node objects = check.require(
        root, "objects", "add \"objects\": [{\"mesh\": \"sphere\", \"material\": ...}]");
    check.requireArray(objects, "a list of objects");
    check.charge(objects, Resource::Objects, objects.value.size());
    if (objects.value.empty()) {
        check.fail(objects,
                   "must hold at least one object; add {\"mesh\": \"sphere\", \"material\": "
                   "{...}}");
    }
    loader::readObjects(check, readers, objects, scene.materials, scene.objects);
    scene.meshWarnings = readers.meshes.warnings();
    scene.meshWarnings.insert(scene.meshWarnings.end(), readers.models.warnings().begin(),
                              readers.models.warnings().end());
    if (check.has(root, "lights")) {
        attachLights(check, check.member(root, "lights"), scene.objects, lights);
    }
    // A glTF model's own lights ("useFileLights"), after the scene's, carried by their nodes.
    lights.lights.insert(lights.lights.end(), readers.modelLights.lights.begin(),
                         readers.modelLights.lights.end());
    scene.modelLights = readers.modelLights.lights.size();
    scene.lights.setAll(std::move(lights));
    // Attached lights start where their objects are at t = 0; the renderer moves them on.
    scene.placeAttachedLights(scene.worldMatrices(0.0));
    if (check.has(root, "sky")) {
        scene.sky = readers.textures.readSky(check, check.member(root, "sky"));
    }
    if (readers.modelLights.camera) {
        loader::placeFileCamera(*readers.modelLights.camera, scene.worldMatrices(0.0), scene);
    }
    if (check.has(root, "environmentLight")) {
        scene.environmentLight = loader::readEnvironmentLight(
            check, check.member(root, "environmentLight"), scene.sky.has_value());
    }
    scene.carryFlashlights();
    scene.loadWarnings = check.warnings();
    return scene;
}

// A file not named .json is read as a scene only when it starts like one ('{' after any
// blank space), so a model in another format (an .fbx, an .stl) is named as such.
bool looksLikeJson(const std::filesystem::path& path) {
    std::error_code error;
    if (!std::filesystem::is_regular_file(path, error)) {
        return true; // a device, a FIFO: never read here; the loader refuses it in its words
    }
    std::ifstream in(path, std::ios::binary);
    char c = 0;
    for (int read = 0; read < 4096 && in.get(c); ++read) {
        if (c != ' ' && c != '\t' && c != '\r' && c != '\n') {
            return c == '{';
        }
    }
    return true; // empty or unreadable: the scene loader says so in its own words
}

} // namespace

Scene parseScene(std::string_view json, const std::string& fileLabel,
                 const std::filesystem::path& baseDirectory, loader::AssetSource assets) {
    if (json.size() > maxSceneFileBytes) {
        throw SceneError(fileLabel + ": cannot read scene file: is larger than " +
                         std::to_string(maxSceneFileBytes / (1024 * 1024)) +
                         " MiB, the limit for a scene file; split it or use fewer objects");
    }
    // Stage 1: parse, recording positions.
    loader::PositionedJson parsed = loader::parsePositionedJson(json);
    const Validator check(fileLabel, json, std::move(parsed.positions));
    if (parsed.error) {
        check.failAt(parsed.error->offset, parsed.error->path, parsed.error->message);
    }
    // Stage 2: validate and convert.
    Readers readers{MeshReader(baseDirectory, assets),
                    TextureReader(AssetReader(baseDirectory, assets)),
                    {},
                    {},
                    {}};
    const Node root{parsed.document, "", loader::Positions::root};
    try {
        return readScene(check, readers, root, fileLabel);
    } catch (const nlohmann::json::exception& ex) {
        // Every check reads the document through typed, checked accessors, so this means a
        // check is missing; it is still reported as one located line, never as a bare
        // library message.
        check.fail(root, std::string("cannot read this scene (") + ex.what() +
                             "); please report it with the file");
    }
}

Scene loadSceneFile(const std::filesystem::path& file) {
    const std::string label = file.string();
    std::string contents;
    try {
        contents = geometry::readRegularFile(file, maxSceneFileBytes);
    } catch (const geometry::FileReadError& ex) {
        using Reason = geometry::FileReadError::Reason;
        const std::string fix =
            ex.reason() == Reason::TooLarge ? "split it or use fewer objects" : "check the path";
        throw SceneError(label + ": cannot read scene file: " + ex.what() + "; " + fix);
    }
    Scene scene = parseScene(contents, label, file.parent_path());
    scene.sourceFile = file;
    return scene;
}

Scene loadScene(const std::string& pathOrName, const ModelSceneOptions& modelOptions) {
    std::error_code ec;
    const std::filesystem::path path(pathOrName);
    if (isModelFile(path)) {
        return loadModelScene(path, modelOptions);
    }
    // An error other than "not found" (a symlink loop, a name too long) is the file's to
    // report, in its own words.
    const bool exists = std::filesystem::exists(path, ec) || ec;
    if (exists || path.extension() == ".json") {
        if (exists && !ec && path.extension() != ".json" && !looksLikeJson(path)) {
            throw SceneError(printableWord(pathOrName, 256) +
                             ": is neither a scene file (JSON) nor a model file shadelab reads; "
                             "give a .json scene or an .obj, .gltf or .glb model");
        }
        return loadSceneFile(path);
    }
    if (path.has_extension()) {
        throw SceneError(printableWord(pathOrName, 256) +
                         ": no such file; check the path (a scene .json, or a model .obj, .gltf "
                         "or .glb)");
    }
    for (const BuiltinScene& builtin : builtinScenes()) {
        if (builtin.name == pathOrName) {
            return loadBuiltinScene(pathOrName);
        }
    }
    std::vector<std::string> names;
    for (const BuiltinScene& builtin : builtinScenes()) {
        names.emplace_back(builtin.name);
    }
    throw SceneError(printableWord(pathOrName, 256) +
                     ": neither a scene file nor a built-in scene; " +
                     suggestion(pathOrName, names, "the built-in scenes") +
                     " (or give the path of a .json file)");
}

} // namespace shadelab::scene
