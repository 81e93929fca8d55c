// SPDX-License-Identifier: MIT
// Reading an OBJ file mesh as a model of parts (see MeshReader.h): its options, its bytes
// (a bounded read of a regular file, or the embedded copy) and its parts, charged to the
// triangle budget before they are built.

#include <algorithm>
#include <cstdint>
#include <exception>
#include <system_error>

#include "geometry/ObjModel.h"
#include "geometry/ObjText.h"
#include "geometry/RegularFile.h"
#include "scene/SceneLoader.h"
#include "scene/Text.h"
#include "scene/loader/MeshReader.h"
#include "scene/loader/Messages.h"

namespace shadelab::scene::loader {
namespace {

// "64 MiB" for a whole number of MiB, else the bytes.
std::string byteSize(std::uint64_t bytes) {
    constexpr std::uint64_t mib = 1024 * 1024;
    return bytes % mib == 0 ? std::to_string(bytes / mib) + " MiB"
                            : std::to_string(bytes) + " bytes";
}

std::string shownFile(const std::filesystem::path& file) {
    return printableWord(file.string(), 256);
}

} // namespace

// "normals" and "creaseDegrees" of a file mesh, each checked where it is written.
geometry::ObjOptions MeshReader::readObjOptions(const Validator& check, const Node& node) {
    geometry::ObjOptions options;
    if (check.has(node, "normals")) {
        options.normals = check.choice(check.member(node, "normals"),
                                       std::vector<std::pair<std::string, geometry::ObjNormals>>{
                                           {"file", geometry::ObjNormals::File},
                                           {"flat", geometry::ObjNormals::Flat},
                                           {"smooth", geometry::ObjNormals::Smooth}},
                                       "normals value");
    }
    if (check.has(node, "creaseDegrees")) {
        const Node crease = check.member(node, "creaseDegrees");
        if (options.normals != geometry::ObjNormals::Smooth) {
            check.failKey(node, "creaseDegrees",
                          "applies only to smooth normals; add \"normals\": \"smooth\" or "
                          "remove it");
        }
        options.creaseDegrees = check.ranged(crease, 0.0, false, 180.0);
    }
    return options;
}

std::string MeshReader::readFileText(const Validator& check, const Node& fileNode,
                                     const std::filesystem::path& file, bool embedded) const {
    const std::string shown = shownFile(file);
    if (embedded) {
        // A built-in scene's model is compiled into the binary (scenes/models/), as its
        // images are, so `render NAME` works from any folder; so is a "builtin:" name's.
        const std::vector<std::uint8_t>* bytes = embeddedAsset(file.generic_string());
        if (bytes == nullptr && source_ == AssetSource::Embedded) {
            check.fail(fileNode, "mesh file not found among the built-in scenes' files: " + shown +
                                     "; add it under scenes/models/");
        }
        if (bytes == nullptr) {
            std::vector<std::string> models;
            for (const std::string& asset : embeddedAssetNames()) {
                if (asset.ends_with(".obj")) {
                    models.push_back(std::string(builtinPrefix) + asset);
                }
            }
            const std::string written = check.string(fileNode);
            check.fail(fileNode, "mesh file " + inQuotes(written) + " is not a built-in file; " +
                                     suggestion(written, models, "the built-in models"));
        }
        return std::string(bytes->begin(), bytes->end());
    }
    // Read here, with a size cap and only if it is a regular file, so the OBJ parser never
    // opens anything itself (geometry/RegularFile.h, ObjText.h).
    const std::uint64_t limit = check.budget().objFileBytes;
    try {
        return geometry::readRegularFile(
            file, static_cast<std::size_t>(std::min<std::uint64_t>(limit, SIZE_MAX - 1)));
    } catch (const geometry::FileReadError& ex) {
        using Reason = geometry::FileReadError::Reason;
        if (ex.reason() == Reason::TooLarge) {
            // The path is right; the limit is what to change.
            check.fail(fileNode, "mesh file " + shown + " is larger than " + byteSize(limit) +
                                     ", the limit for an OBJ file; raise it with the "
                                     "environment variable SHADELAB_MAX_OBJ_BYTES=N (bytes)");
        }
        if (ex.reason() == Reason::NotFound) {
            check.fail(fileNode, "mesh file not found: " + shown +
                                     "; check the path, which is relative to the scene "
                                     "file's folder");
        }
        if (ex.reason() == Reason::NotRegular) {
            check.fail(fileNode,
                       "mesh file " + shown + " " + ex.what() + "; give the path of an OBJ file");
        }
        check.fail(fileNode,
                   "cannot read mesh file " + shown + ": " + ex.what() + "; check the path");
    }
}

MeshChoice MeshReader::readFile(const Validator& check, const Node& node, std::string& label) {
    check.checkKeys(node, {"file", "normals", "creaseDegrees", "materials", "useFileLights"},
                    " in a file mesh");
    const Node fileNode = check.member(node, "file");
    const std::string name = check.string(fileNode);
    if (name.empty()) {
        check.fail(fileNode, "must not be empty; give the path of an OBJ file");
    }
    const geometry::ObjOptions options = readObjOptions(check, node);
    MaterialSource materials = MaterialSource::Default;
    if (check.has(node, "materials")) {
        materials =
            check.choice(check.member(node, "materials"),
                         std::vector<std::pair<std::string, MaterialSource>>{
                             {"file", MaterialSource::File}, {"scene", MaterialSource::Scene}},
                         "materials value");
    }
    const bool useFileLights =
        check.has(node, "useFileLights") && check.boolean(check.member(node, "useFileLights"));
    const bool builtin = name.starts_with(builtinPrefix);
    const bool embedded = builtin || source_ == AssetSource::Embedded;
    std::filesystem::path file(builtin ? name.substr(builtinPrefix.size()) : name);
    if (file.is_relative() && !embedded) {
        file = base_ / file;
    }
    file = file.lexically_normal();
    if (check.has(node, "useFileLights") && !geometry::isGltfFile(file)) {
        check.failKey(node, "useFileLights",
                      "applies to glTF files only (an OBJ file has no lights); remove it");
    }
    std::string key;
    if (embedded) {
        key = "embedded:" + file.generic_string();
    } else {
        std::error_code ec;
        const std::filesystem::path canonical = std::filesystem::weakly_canonical(file, ec);
        key = "file:" + (ec ? file.string() : canonical.string());
    }
    // One file read with other normals is another mesh.
    const std::string meshKey = key + "|normals " +
                                std::to_string(static_cast<int>(options.normals)) + " " +
                                std::to_string(options.creaseDegrees);
    label = name;
    const auto choiceOf = [materials,
                           useFileLights](const std::shared_ptr<const FileModel>& model) {
        return MeshChoice{model->parts.size() == 1 ? model->parts.front().mesh : nullptr, model,
                          materials, useFileLights};
    };
    if (auto it = models_.find(meshKey); it != models_.end()) {
        std::uint64_t triangles = it->second->gltf ? it->second->gltf->drawnTriangles : 0;
        for (const FilePart& part : it->second->parts) {
            triangles += part.mesh->triangleCount();
        }
        check.charge(node, Resource::Triangles, triangles);
        return choiceOf(it->second);
    }
    if (geometry::isGltfFile(file)) {
        MeshChoice choice = readGltf(check, node, file, embedded, key, materials);
        models_.emplace(meshKey, choice.model);
        choice.useFileLights = useFileLights;
        return choice;
    }
    std::string text = readFileText(check, fileNode, file, embedded);
    try {
        const geometry::ObjText obj = geometry::sanitizeObj(text);
        text = std::string(); // the rewritten copy is all the parser needs
        check.charge(node, Resource::Triangles, obj.triangles);
        // Each part becomes an object (ModelParts.h), charged where it is made; a model with
        // more parts than the whole budget allows is refused before they are cut out.
        if (obj.parts.size() > 1 && obj.parts.size() > check.budget().objects) {
            check.charge(node, Resource::Objects, obj.parts.size());
        }
        std::vector<std::string> read;
        std::vector<geometry::ObjPart> parts = geometry::loadObjParts(obj, options, &read);
        for (const std::string& warning : read) {
            warnings_.push_back("mesh file " + shownFile(file) + ": " + warning);
        }
        auto model = std::make_shared<FileModel>();
        model->key = key;
        model->shownName = shownFile(file);
        model->folder = file.parent_path();
        model->embedded = embedded;
        model->libraries = obj.libraries;
        for (geometry::ObjPart& part : parts) {
            model->parts.push_back(
                {part.key, std::make_shared<const geometry::MeshData>(std::move(part.mesh))});
        }
        models_.emplace(meshKey, model);
        return choiceOf(model);
    } catch (const SceneError&) {
        throw;
    } catch (const std::exception& ex) {
        check.fail(fileNode, "cannot load mesh file " + shownFile(file) + ": " +
                                 escapeControls(ex.what()) +
                                 "; check that it is a valid Wavefront OBJ file");
    }
}

} // namespace shadelab::scene::loader
