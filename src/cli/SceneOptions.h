// SPDX-License-Identifier: MIT
#pragma once
// The options that choose and adjust a scene, shared by render, view, compare and bench:
// SCENE, --size, --model, --shading, --time, --preset, --exposure, --tonemap, --term.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "cli/Arguments.h"
#include "lighting/ModelFile.h"
#include "scene/Scene.h"

namespace shadelab::cli {

struct SceneRequest {
    scene::Scene scene;
    scene::ImageSize size;
    double timeSeconds = 0.0;
    std::vector<std::string> warnings; // sceneWarnings(), to print once the command worked
};

// `extra` plus --size, --model (a name or a .brdf file, cli/ModelChoice.h), --set, --shading,
// --time, --exposure, --tonemap, --preset (a flag: lighting::Preset) and --file-lights (a
// flag: a glTF model opened alone brings its lights and camera, scene/ModelScene.h).
std::vector<OptionSpec> withSceneOptions(std::vector<OptionSpec> extra);

// Loads positional SCENE (default four-spheres) and applies the options. Throws UsageError
// for a bad option, scene::SceneError for a bad scene.
SceneRequest parseSceneRequest(const Arguments& parsed);

// "--term all|ambient|diffuse|specular|emissive" (docs/lighting.md, "Term views"); all when
// absent.
lighting::Term parseTerm(const Arguments& parsed);
// A model file's c(L) is one whole, not split into diffuse and specular, so those two views of
// it are refused (UsageError) rather than drawn wrong; all, ambient and emissive are exact.
void checkTermForModelFile(const lighting::ModelFile& file, lighting::Term term);

// "--save-scene PATH.json" (render, view: the scene drawn, written to be edited), checked
// before anything is loaded.
std::optional<std::filesystem::path> parseSaveScene(const Arguments& parsed,
                                                    const std::string& command);

// "--model M" -> id, with the list of models and a did-you-mean on error.
lighting::ModelId parseModel(const std::string& name, const std::string& option);
lighting::Shading parseShading(const std::string& name, const std::string& option);

} // namespace shadelab::cli
