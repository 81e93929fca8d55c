// SPDX-License-Identifier: MIT
#pragma once
// --model NAME or --model PATH.brdf (docs/model-files.md), and --set NAME=VALUE: what every
// command that takes a model parses, so a model file goes wherever a model name goes.

#include <memory>
#include <string>
#include <vector>

#include "cli/Arguments.h"
#include "lighting/Material.h"
#include "lighting/ModelFile.h"
#include "scene/Scene.h"

namespace shadelab::cli {

struct ModelChoice {
    lighting::ModelId id = 0;                        // the built-in model, when file is null
    std::shared_ptr<const lighting::ModelFile> file; // a model file's model
    std::string label; // for titles and messages: the model's name or the file's path

    // `material` drawn with this model (Scene::overrideModelFile's rule for a file).
    void applyTo(lighting::Material& material) const;
    void applyTo(scene::Scene& scene) const;
};

// A built-in name (UsageError with a did-you-mean otherwise) or a path ending in .brdf, read
// and parsed here (lighting::ModelFileError, located in the file, on a mistake).
ModelChoice parseModelChoice(const std::string& text, const std::string& option);

// --set NAME=VALUE, repeatable: a model file's parameter (checked against its declaration) or
// a row of lighting/Parameters.h, set on every material of `scene` that has it. VALUE is a
// number, r,g,b, or true/false. UsageError naming the option on a mistake.
void applySetOptions(const std::vector<std::string>& sets, scene::Scene& scene);

} // namespace shadelab::cli
