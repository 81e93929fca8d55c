// SPDX-License-Identifier: MIT
#pragma once
// Reading an object's "mesh": a built-in mesh by name, its parametric form or an OBJ file.
// Objects that name the same mesh share one MeshData, so each is built or loaded only once.
// An OBJ file is read as a model of parts (geometry/ObjModel.h): its materials are read later,
// by the object that uses it (ModelMaterials.h), since the scene may not want them.

#include <filesystem>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "geometry/GltfModel.h"
#include "geometry/MeshData.h"
#include "geometry/Meshes.h"
#include "geometry/ObjText.h"
#include "scene/loader/AssetReader.h"
#include "scene/loader/Validator.h"

namespace shadelab::scene::loader {

// One part of an OBJ model, drawn as an object of its own (ObjectReader).
struct FilePart {
    geometry::ObjPartKey key; // its o/g name and usemtl material, each possibly empty
    std::shared_ptr<const geometry::MeshData> mesh;
};

// A glTF model as read (GltfParts.h makes its objects): the file's data, with each
// primitive's mesh shared, by mesh and then primitive.
struct GltfFileModel {
    geometry::GltfModel model; // its meshes' MeshData moved out into `meshes`
    std::vector<std::vector<std::shared_ptr<const geometry::MeshData>>> meshes;
    std::uint64_t drawnTriangles = 0; // over every node, what an object that uses it is charged
};

// An OBJ or glTF model as read: where it is, what libraries it names, and its parts.
struct FileModel {
    std::string key;              // the mesh cache's, without the normals; equal keys, same file
    std::string shownName;        // the file as messages name it
    std::filesystem::path folder; // where its mtllib names are looked up: on disk, or embedded
    bool embedded = false;
    std::vector<geometry::ObjLibrary> libraries;
    std::vector<FilePart> parts;               // at least one for an OBJ file; none for glTF
    std::shared_ptr<const GltfFileModel> gltf; // only for a .gltf or .glb file
};

// The "materials" key of a file mesh (docs/scene-format.md).
enum class MaterialSource { Default, File, Scene };

// What an object's "mesh" gives: a mesh to draw, or (an OBJ file) a model of parts.
struct MeshChoice {
    std::shared_ptr<const geometry::MeshData> mesh; // empty for a model of several parts
    std::shared_ptr<const FileModel> model;         // only for an OBJ file
    MaterialSource materials = MaterialSource::Default;
    bool useFileLights = false; // a glTF model's lights and first camera (GltfLights.h)
};

class MeshReader {
public:
    // Relative mesh file paths are resolved against `baseDirectory`, the scene file's folder;
    // a built-in scene's (AssetSource::Embedded) among the files compiled into the binary.
    MeshReader(std::filesystem::path baseDirectory, AssetSource source)
        : base_(std::move(baseDirectory)), source_(source) {}

    // The mesh `node` describes; `label` is set to what the UI calls it, e.g. "sphere 48x31".
    // A file may be named "builtin:models/vase.obj", wherever the scene lies (AssetReader.h).
    MeshChoice read(const Validator& check, const Node& node, std::string& label);

    // What the mesh files read so far could be read past, one line each naming the file.
    const std::vector<std::string>& warnings() const { return warnings_; }

private:
    MeshChoice readFile(const Validator& check, const Node& node, std::string& label);
    MeshChoice readGltf(const Validator& check, const Node& node, const std::filesystem::path& file,
                        bool embedded, const std::string& key, MaterialSource materials);
    static geometry::ObjOptions readObjOptions(const Validator& check, const Node& node);
    std::string readFileText(const Validator& check, const Node& fileNode,
                             const std::filesystem::path& file, bool embedded) const;

    std::filesystem::path base_;
    AssetSource source_;
    // By "sphere SxT", a built-in name, or "file:" and the canonical path.
    std::unordered_map<std::string, std::shared_ptr<const geometry::MeshData>> meshes_;
    std::unordered_map<std::string, std::shared_ptr<const FileModel>> models_; // OBJ files
    std::vector<std::string> warnings_;
};

} // namespace shadelab::scene::loader
