// SPDX-License-Identifier: MIT
#pragma once
// Reading the scene file's "objects": each object, its "children" depth first, and the rules
// of the hierarchy (SCENE_FORMAT.md, Hierarchy): a group has children and no mesh, names are
// unique in the whole scene, and objects are numbered parent first, then its children.

#include <map>
#include <string>
#include <vector>

#include "scene/Scene.h"
#include "scene/loader/GltfLights.h"
#include "scene/loader/InlineMaterials.h"
#include "scene/loader/MeshReader.h"
#include "scene/loader/ModelMaterials.h"
#include "scene/loader/TextureReader.h"
#include "scene/loader/Validator.h"

namespace shadelab::scene::loader {

// The readers that share what they load between the objects of one scene.
struct Readers {
    MeshReader meshes;
    TextureReader textures;
    ModelMaterials models;           // the materials of OBJ models' own libraries
    ModelLights modelLights;         // glTF models' lights and camera ("useFileLights")
    InlineMaterials inlineMaterials; // the unnamed materials, each once
};

// Appends the objects of the list `list` (and all their children) to `objects`, in depth-first
// order; `parent` is the index their parent has there, -1 for the top level. Their materials
// go into `table`, which holds the file's named materials already.
void readObjects(const Validator& check, Readers& readers, const Node& list, MaterialTable& table,
                 std::vector<Object>& objects, int parent = -1);

} // namespace shadelab::scene::loader
