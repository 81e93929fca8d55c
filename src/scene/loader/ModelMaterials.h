// SPDX-License-Identifier: MIT
#pragma once
// The materials of an OBJ model's own libraries (`mtllib`), read once per model through the
// confined file access of ModelFiles.h, with the images their maps name (ModelMaps.h); and the
// mapping of an MTL material onto the lighting parameters, which goes through the parameter table
// (lighting/Parameters.h) by key, so every value is range-checked as a scene file's is.
// docs/scene-format.md ("Materials from the file") gives the mapping, `illum` included.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "geometry/MtlText.h"
#include "scene/Scene.h"
#include "scene/loader/MeshReader.h"
#include "scene/loader/ModelMaps.h"
#include "scene/loader/TextureReader.h"
#include "scene/loader/Validator.h"

namespace shadelab::scene::loader {

// One material of a library, as the file gives it, with its decoded maps.
struct FileMaterial {
    geometry::MtlMaterial mtl;
    FileMaps maps;       // empty where none are given or found
    std::string library; // the .mtl it came from, for messages
};

class ModelMaterials {
public:
    // The materials of `model`'s libraries by name (the first definition of a name wins, as in
    // mainstream loaders); empty when it names none or none is found. A missing library or
    // image is a warning (the part keeps the scene's material, or draws untextured); one that
    // is refused (outside the folder, a link, not a regular file, too large) or malformed is
    // an error at `fileNode`.
    const std::map<std::string, FileMaterial>& read(const Validator& check, const Node& fileNode,
                                                    const FileModel& model,
                                                    TextureReader& textures);

    // `base` (the object's material, or the default) with what `file` gives, each value checked
    // against its parameter's range; errors at `fileNode`.
    SurfaceMaterial apply(const Validator& check, const Node& fileNode, const FileMaterial& file,
                          const SurfaceMaterial& base);

    // What was read past, one line each naming the model file.
    const std::vector<std::string>& warnings() const { return warnings_; }
    // Adds a line, unless it is already there.
    void warnOnce(const std::string& line);

private:
    void readLibrary(const Validator& check, const Node& fileNode, const FileModel& model,
                     const geometry::ObjLibrary& library, TextureReader& textures,
                     std::map<std::string, FileMaterial>& out);

    std::map<std::string, std::map<std::string, FileMaterial>> byModel_; // by FileModel::key
    std::vector<std::string> warnings_;
};

} // namespace shadelab::scene::loader
