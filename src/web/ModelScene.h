// SPDX-License-Identifier: MIT
#pragma once
// A model file opened alone on the page (an OBJ with its .mtl, a .gltf with its .bin, a .glb):
// placed in a default scene, with two lights and an ambient term, and a camera that frames
// it whole (docs/web.md, The user's files).

#include <string>

#include "scene/Scene.h"

namespace shadelab::web {

// Writes the default scene next to `modelPath` (as MODEL.scene.json, so the loader's messages
// name it and the model's own paths resolve beside it), loads it and frames the model.
// Throws the loader's one-line error.
scene::Scene loadModelScene(const std::string& modelPath);

// Points the camera at the objects' bounding box from the front, above and to the right, far
// enough that all of it is in view.
void frameObjects(scene::Scene& scene);

} // namespace shadelab::web
