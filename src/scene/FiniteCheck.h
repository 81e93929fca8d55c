// SPDX-License-Identifier: MIT
#pragma once
// Refusing a frame whose maths is not finite. Every number of a scene file is finite, and yet
// the matrices made from them may not be: a spin at --time 1e308 turns by infinity degrees, a
// camera at 3e38 overflows lookAt's dot products, a target 1e-45 from the eye normalises a
// vector of length 0. The GPU then draws nothing, and a black picture with exit status 0 would
// say all went well. So the matrices are checked for the size and time actually rendered,
// before any GL work, and the error names the camera or the object.

#include "scene/Scene.h"

namespace shadelab::scene {

// Throws SceneError "LABEL: camera: ..." or "LABEL: objects[i] ('name'): ..." when the view,
// projection, a model or a normal matrix at `timeSeconds` has a non-finite element. LABEL is
// the scene file, or "built-in scene 'NAME'".
void requireFiniteMatrices(const Scene& scene, ImageSize size, double timeSeconds);

} // namespace shadelab::scene
