// SPDX-License-Identifier: MIT
#pragma once
// The options that choose and adjust a scene, shared by render, view, compare and bench:
// SCENE, --size, --model, --shading, --time, --preset, --exposure, --tonemap.

#include <string>
#include <vector>

#include "cli/Arguments.h"
#include "scene/Scene.h"

namespace shadelab::cli {

struct SceneRequest {
    scene::Scene scene;
    scene::ImageSize size;
    double timeSeconds = 0.0;
    std::vector<std::string> warnings; // sceneWarnings(), to print once the command worked
};

// `extra` plus --size, --model, --shading, --time, --exposure, --tonemap and --preset (a flag:
// lighting::Preset).
std::vector<OptionSpec> withSceneOptions(std::vector<OptionSpec> extra);

// Loads positional SCENE (default four-spheres) and applies the options. Throws UsageError
// for a bad option, scene::SceneError for a bad scene.
SceneRequest parseSceneRequest(const Arguments& parsed);

// "--model M" -> id, with the list of models and a did-you-mean on error.
lighting::ModelId parseModel(const std::string& name, const std::string& option);
lighting::Shading parseShading(const std::string& name, const std::string& option);

} // namespace shadelab::cli
