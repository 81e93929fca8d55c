// SPDX-License-Identifier: MIT
#include "cli/ModelChoice.h"

#include "cli/SceneOptions.h"
#include "lighting/Parameters.h"
#include "lighting/Registry.h"

namespace shadelab::cli {
namespace {

struct SetOption {
    std::string name;
    glm::vec3 value;
    std::string text; // as given, for messages
};

SetOption parseSet(const std::string& text) {
    const std::size_t equals = text.find('=');
    if (equals == std::string::npos || equals == 0 || equals + 1 == text.size()) {
        throw UsageError("--set '" + text +
                         "' is not NAME=VALUE; write e.g. --set h=40 or "
                         "--set rd=0.8,0.2,0.2");
    }
    SetOption set{text.substr(0, equals), glm::vec3(0.0f), text};
    const std::string value = text.substr(equals + 1);
    if (value == "true" || value == "false") {
        set.value = glm::vec3(value == "true" ? 1.0f : 0.0f);
        return set;
    }
    const std::vector<std::string> parts = splitList(value, "--set " + set.name);
    if (parts.size() != 1 && parts.size() != 3) {
        throw UsageError("--set " + text + ": give one number or three (r,g,b)");
    }
    for (std::size_t c = 0; c < 3; ++c) {
        set.value[static_cast<int>(c)] =
            static_cast<float>(parseNumber(parts[parts.size() == 3 ? c : 0], "--set " + set.name));
    }
    return set;
}

// Sets `set` on `material` if the material has it; true when it did.
bool setOn(lighting::Material& material, const SetOption& set) {
    if (material.file) {
        if (const auto index = material.file->indexOf(set.name)) {
            const lighting::ModelParameter& p = material.file->parameters[*index];
            if (const std::string problem = lighting::modelValueProblem(p, set.value);
                !problem.empty()) {
                throw UsageError("--set " + set.text + ": " + set.name + " of " +
                                 material.file->fileName + " is " + problem);
            }
            lighting::setModelFileValue(material, *index, set.value);
            return true;
        }
        return false;
    }
    const lighting::Parameter* row = lighting::findParameter(set.name);
    const lighting::ModelInfo& info = lighting::model(material.model);
    if (row == nullptr || (std::find(info.parameters.begin(), info.parameters.end(), row->key) ==
                               info.parameters.end() &&
                           !lighting::isSurfaceParameter(*row))) {
        return false;
    }
    const bool colour = row->kind == lighting::ParameterKind::Colour;
    for (int c = 0; c < (colour ? 3 : 1); ++c) {
        if (!row->valid.contains(set.value[c])) {
            throw UsageError("--set " + set.text + ": " + set.name + " is " +
                             row->valid.describe(row->kind));
        }
    }
    lighting::setValue(*row, material, set.value);
    return true;
}

} // namespace

void ModelChoice::applyTo(lighting::Material& material) const {
    if (file) {
        lighting::useModelFileKeeping(material, file);
    } else {
        lighting::useModelFile(material, nullptr);
        material.model = id;
    }
}

void ModelChoice::applyTo(scene::Scene& scene) const {
    if (file) {
        scene.overrideModelFile(file);
    } else {
        scene.overrideModel(id);
    }
}

ModelChoice parseModelChoice(const std::string& text, const std::string& option) {
    ModelChoice choice;
    if (lighting::isModelFileName(text)) {
        choice.file = lighting::loadModelFile(text);
        choice.label = text;
        return choice;
    }
    choice.id = parseModel(text, option);
    choice.label = std::string(lighting::model(choice.id).name);
    return choice;
}

void applySetOptions(const std::vector<std::string>& sets, scene::Scene& scene) {
    for (const std::string& text : sets) {
        const SetOption set = parseSet(text);
        bool used = false;
        std::vector<std::string> names;
        // Every material the scene holds once, named or an object's own.
        for (const scene::MaterialId id : scene.materialsHeld()) {
            lighting::Material m = scene.materials[id].params;
            if (setOn(m, set)) {
                scene.materials.edit(id).params = m;
                used = true;
            }
            if (m.file) {
                for (const lighting::ModelParameter& p : m.file->parameters) {
                    names.push_back(p.name);
                }
            }
        }
        if (!used) {
            throw UsageError("--set " + text + ": no material of the scene has a parameter '" +
                             set.name + "'" + didYouMean(set.name, names));
        }
    }
}

} // namespace shadelab::cli
