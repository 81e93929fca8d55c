// SPDX-License-Identifier: MIT
#pragma once
// Reading the scene file's "camera" object into the scene's camera.

#include "scene/Scene.h"
#include "scene/loader/Validator.h"

namespace shadelab::scene::loader {

// Sets scene.camera from `node`; the aspect ratio comes from scene.size, so read the size first.
void readCamera(const Validator& check, const Node& node, Scene& scene);

} // namespace shadelab::scene::loader
