// SPDX-License-Identifier: MIT
#pragma once
// An MTL material's maps as a scene material's texture and maps (docs/scene-format.md, "OBJ
// maps"): map_Kd the texture, map_d its alpha, map_Bump / bump / norm the normal map (a grey
// image being a height map, made into normals), map_Ks the specular map and map_Ns the
// roughness map. Every image is read through ModelFiles.h's confined access, decoded and
// charged to the texel budget as map_Kd's always was, and shared by every use.

#include <functional>
#include <optional>
#include <string>

#include "geometry/MtlText.h"
#include "scene/Texture.h"
#include "scene/loader/MeshReader.h"
#include "scene/loader/TextureReader.h"
#include "scene/loader/Validator.h"

namespace shadelab::scene::loader {

struct FileMaps {
    SurfaceTexture texture;              // map_Kd (its alpha map_d's), or white with map_d's alpha
    bool colourImage = false;            // map_Kd was drawn: without a Kd, rd is then 1
    bool alphaMap = false;               // map_d was drawn: the part is see-through
    SurfaceMaps maps;                    // normal, specular and roughness
    std::optional<float> normalStrength; // the bump map's -bm, checked against normalStrength
};

struct MapSource {
    const Validator& check;
    const Node& fileNode;
    const FileModel& model;
    const std::string& library; // the .mtl, relative to the model's folder
    TextureReader& textures;
    const std::function<void(const std::string&)>& warnOnce;
};

// A map that is not found is a warning, and the part is drawn without it; a refused or
// undecodable image, or a -bm out of normalStrength's range, is an error at the file node.
// Options that are not drawn are a warning each, naming the .mtl, its line and the option.
FileMaps readModelMaps(const MapSource& source, const geometry::MtlMaterial& mtl);

} // namespace shadelab::scene::loader
