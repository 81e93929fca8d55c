#pragma once
// Reading an object's "mesh": a built-in mesh by name, its parametric form or an OBJ file.
// Objects that name the same mesh share one MeshData, so each is built or loaded only once.

#include <filesystem>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "geometry/MeshData.h"
#include "geometry/Meshes.h"
#include "scene/loader/AssetReader.h"
#include "scene/loader/Validator.h"

namespace shadelab::scene::loader {

class MeshReader {
public:
    // Relative mesh file paths are resolved against `baseDirectory`, the scene file's folder;
    // a built-in scene's (AssetSource::Embedded) among the files compiled into the binary.
    MeshReader(std::filesystem::path baseDirectory, AssetSource source)
        : base_(std::move(baseDirectory)), source_(source) {}

    // The mesh `node` describes; `label` is set to what the UI calls it, e.g. "sphere 48x31".
    std::shared_ptr<const geometry::MeshData> read(const Validator& check, const Node& node,
                                                   std::string& label);

    // What the mesh files read so far could be read past, one line each naming the file.
    const std::vector<std::string>& warnings() const { return warnings_; }

private:
    std::shared_ptr<const geometry::MeshData> readFile(const Validator& check, const Node& node,
                                                       std::string& label);
    static geometry::ObjOptions readObjOptions(const Validator& check, const Node& node);
    std::string readFileText(const Validator& check, const Node& fileNode,
                             const std::filesystem::path& file) const;

    std::filesystem::path base_;
    AssetSource source_;
    // By "sphere SxT", a built-in name, or "file:" and the canonical path.
    std::unordered_map<std::string, std::shared_ptr<const geometry::MeshData>> meshes_;
    std::vector<std::string> warnings_;
};

} // namespace shadelab::scene::loader
