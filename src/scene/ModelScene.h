// SPDX-License-Identifier: MIT
#pragma once
// A model file opened alone (`shadelab view duck.glb`, `render teapot.obj`): placed in a default
// scene that frames it, lights it with a key, a fill and a rim light and draws it with the
// file's own materials (docs/scene-format.md, "A model file alone"). The scene is made as JSON
// text and read by the same loader as a file, so `--save-scene` writes exactly what is drawn.

#include <filesystem>
#include <string>

#include <glm/vec3.hpp>

#include "scene/Scene.h"

namespace shadelab::scene {

struct ModelSceneOptions {
    bool fileLights = false; // --file-lights: the glTF file's lights and first camera
};

// Whether `path` names a model file by its extension: .obj, .gltf or .glb, in any case.
bool isModelFile(const std::filesystem::path& path);

// The documented framing of a world-space bounding box [low, high] (docs/scene-format.md): the
// camera looks at its centre along (1, 1, 2), from where the box's bounding sphere
// fills the vertical field of view with a margin.
struct Framing {
    glm::dvec3 eye, target;
    double fovYDegrees, near, far;
};
Framing frameBounds(const glm::dvec3& low, const glm::dvec3& high);

// The default scene of `model`. Throws SceneError with one line that names the model file (not
// the scene made around it) for a file that is missing, is not a model, or is refused.
Scene loadModelScene(const std::filesystem::path& model, const ModelSceneOptions& options = {});

} // namespace shadelab::scene
