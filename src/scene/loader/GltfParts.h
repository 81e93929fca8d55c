// SPDX-License-Identifier: MIT
#pragma once
// An object whose mesh is a glTF model: the model's node tree becomes the object's parts, one
// object per node (its matrix a MatrixStep) and, where a node's mesh has several primitives, one
// per primitive below it; each is named "OBJECT/NODE" (and "OBJECT/NODE/PRIMITIVE") and so
// pickable, and drawn with the file's material (GltfMaterials.h) unless the scene says
// "materials": "scene" (docs/scene-format.md, "glTF models").

#include <vector>

#include "scene/Scene.h"
#include "scene/loader/ModelParts.h"

namespace shadelab::scene::loader {

// Whether the model has materials of its own that the object uses.
bool usesGltfMaterials(const Validator& check, const Node& meshNode, const MeshChoice& choice);

// The parts of `object` in depth-first order; each part's `parent` is -1 for `object` itself,
// else the index of its parent among the returned parts (the caller makes them absolute).
// Charged to the objects budget.
std::vector<Object> readGltfParts(const Validator& check, const Node& meshNode,
                                  const MeshChoice& choice, MaterialId base, ModelReaders readers,
                                  Object& object);

} // namespace shadelab::scene::loader
