#pragma once
// Reading an object's "mesh": a built-in mesh by name, its parametric form or an OBJ file.
// Objects that name the same mesh share one MeshData, so each is built or loaded only once.

#include <filesystem>
#include <memory>
#include <string>
#include <unordered_map>

#include "geometry/MeshData.h"
#include "scene/loader/Validator.h"

namespace shadelab::scene::loader {

class MeshReader {
public:
    // Relative mesh file paths are resolved against `baseDirectory`, the scene file's folder.
    explicit MeshReader(std::filesystem::path baseDirectory) : base_(std::move(baseDirectory)) {}

    // The mesh `node` describes; `label` is set to what the UI calls it, e.g. "sphere 48x31".
    std::shared_ptr<const geometry::MeshData> read(const Validator& check, const Node& node,
                                                   std::string& label);

private:
    std::filesystem::path base_;
    // By "sphere SxT", a built-in name, or "file:" and the canonical path.
    std::unordered_map<std::string, std::shared_ptr<const geometry::MeshData>> meshes_;
};

} // namespace shadelab::scene::loader
