// SPDX-License-Identifier: MIT
#include "cli/SceneWarnings.h"

#include <cstdio>
#include <set>

#include "lighting/ModelFile.h"
#include "lighting/Registry.h"

namespace shadelab::cli {

namespace {
// Below this a lens is a telescope; 1.05 is 60 degrees in radians, the usual slip.
constexpr float minPlausibleFovYDegrees = 5.0f;
} // namespace

std::vector<std::string> sceneWarnings(const scene::Scene& scene) {
    std::vector<std::string> warnings = scene.loadWarnings;
    const std::string where = scene.sourceFile   ? scene.sourceFile->string()
                              : scene.madeSource ? scene.madeSource->model.string()
                                                 : "built-in scene " + scene.name;
    for (const std::string& warning : scene.meshWarnings) {
        // A model opened alone is the scene: "MODEL: ...", not "MODEL: mesh file MODEL: ...".
        const std::string named = "mesh file ";
        warnings.push_back(scene.madeSource && warning.rfind(named, 0) == 0
                               ? warning.substr(named.size())
                               : where + ": " + warning);
    }
    const float fovY = scene.camera.desc().fovYDegrees;
    if (fovY < minPlausibleFovYDegrees) {
        char value[32];
        std::snprintf(value, sizeof value, "%g", static_cast<double>(fovY));
        warnings.push_back(where + ": camera.fovY is " + value +
                           " degrees, a very narrow view; fovY is in degrees, not radians "
                           "(60 degrees is 1.047 radians)");
    }
    bool everyModelLit = !scene.objects.empty();
    for (const scene::Object& object : scene.objects) {
        everyModelLit = everyModelLit && lighting::model(scene.materialOf(object).model).usesLights;
    }
    if (scene.lights.lights().empty() && everyModelLit) {
        warnings.push_back(where +
                           ": the scene has no lights, so every object shows only its ambient "
                           "term; add one to \"lights\", e.g. {\"type\": \"point\", "
                           "\"position\": [0, 5, 5]}");
    }
    // The environment light has a rule for each built-in model only (docs/model-files.md).
    std::set<std::string> leftOut;
    for (const scene::Object& object : scene.objects) {
        const auto& file = scene.materialOf(object).file;
        if (scene.environmentLight && object.mesh && file &&
            leftOut.insert(file->fileName).second) {
            warnings.push_back(where + ": the environment light leaves the model of " +
                               file->fileName +
                               " out (a model file is lit by the scene's lights and ambient "
                               "only); use a built-in model to see the sky's light on it");
        }
    }
    return warnings;
}

void printWarnings(const std::vector<std::string>& warnings, const std::string& command) {
    for (const std::string& warning : warnings) {
        std::fprintf(stderr, "shadelab %s: warning: %s\n", command.c_str(), warning.c_str());
    }
}

} // namespace shadelab::cli
