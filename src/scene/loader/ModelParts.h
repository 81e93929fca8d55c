// SPDX-License-Identifier: MIT
#pragma once
// An object whose mesh is an OBJ model: its material (the file's, the scene's, or both) and,
// for a model of several parts, one object per part, each a child of the object, named
// "OBJECT/PART" and so pickable on its own (docs/scene-format.md, "Models of parts").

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

struct ModelReaders {
    TextureReader& textures;
    ModelMaterials& materials;
    ModelLights& lights;  // a glTF model's, with "useFileLights" (GltfLights.h)
    MaterialTable& table; // the scene's: the parts' materials become entries of it
    InlineMaterials& inlineMaterials;
};

// Whether the object's own "material" may be left out: when the model's file materials are
// used (docs/scene-format.md); reads the libraries if so.
bool usesFileMaterials(const Validator& check, const Node& meshNode, const MeshChoice& choice,
                       ModelReaders readers);

// Sets `object`'s mesh and material from `choice` (`base` is the object's own material, or the
// default; a part drawn with it holds that entry, and the parts that share one material of the
// file share one new entry), and returns the objects of its parts, without their parent index,
// which the caller sets: -1 for `object`, else the index of the part's parent among the returned
// parts (a glTF model's node tree, GltfParts.h); empty for a model of one part. The parts are
// charged to the objects budget.
std::vector<Object> readModelParts(const Validator& check, const Node& meshNode,
                                   const MeshChoice& choice, MaterialId base, ModelReaders readers,
                                   Object& object);

} // namespace shadelab::scene::loader
