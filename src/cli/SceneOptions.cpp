// SPDX-License-Identifier: MIT
#include "cli/SceneOptions.h"

#include "cli/ModelChoice.h"
#include "cli/SceneWarnings.h"
#include "lighting/Evaluate.h"
#include "lighting/ModelFile.h"
#include "lighting/Registry.h"
#include "lighting/Terms.h"
#include "scene/SceneLoader.h"

namespace shadelab::cli {

std::vector<OptionSpec> withSceneOptions(std::vector<OptionSpec> extra) {
    for (const char* name : {"--size", "--model", "--shading", "--time", "--exposure", "--tonemap",
                             "--set", "--term"}) {
        extra.push_back({name, "", true});
    }
    extra.push_back({"--preset", "", false});
    extra.push_back({"--file-lights", "", false});
    return extra;
}

lighting::ModelId parseModel(const std::string& name, const std::string& option) {
    if (const auto id = lighting::findModel(name)) {
        return *id;
    }
    std::vector<std::string> names;
    std::string list;
    for (const lighting::ModelInfo& m : lighting::models()) {
        names.emplace_back(m.name);
        list += (list.empty() ? "" : ", ") + std::string(m.name);
    }
    throw UsageError(option + " '" + name + "' is not a lighting model" + didYouMean(name, names) +
                     " (models: " + list + ")");
}

lighting::Shading parseShading(const std::string& name, const std::string& option) {
    if (const auto shading = lighting::findShading(name)) {
        return *shading;
    }
    std::string list;
    for (const std::string& shading : lighting::shadingNames()) {
        list += (list.empty() ? "" : ", ") + shading;
    }
    throw UsageError(option + " '" + name + "' is not a shading mode" +
                     didYouMean(name, lighting::shadingNames()) + " (" + list + ")");
}

lighting::Term parseTerm(const Arguments& parsed) {
    const auto text = parsed.value("--term");
    return text ? *lighting::findTerm(choice(*text, "--term", lighting::termNames()))
                : lighting::Term::All;
}

void checkTermForModelFile(const lighting::ModelFile& file, lighting::Term term) {
    if (term == lighting::Term::Diffuse || term == lighting::Term::Specular) {
        throw UsageError("--term " + std::string(lighting::termName(term)) + ": model file '" +
                         file.fileName +
                         "' does not split its lighting into diffuse and specular; use "
                         "--term all, ambient or emissive with it");
    }
}

static void checkTermFor(const scene::Scene& scene, lighting::Term term) {
    for (const scene::Object& object : scene.objects) {
        if (const auto& file = scene.surfaceOf(object).params.file) {
            checkTermForModelFile(*file, term);
        }
    }
}

SceneRequest parseSceneRequest(const Arguments& parsed) {
    // Options are checked before the scene is loaded, so a typo costs no loading time.
    std::optional<scene::ImageSize> size;
    if (const auto text = parsed.value("--size")) {
        size = parseSize(*text, "--size");
    }
    std::optional<ModelChoice> model;
    if (const auto text = parsed.value("--model")) {
        model = parseModelChoice(*text, "--model"); // a .brdf file is read and checked here
    }
    std::optional<lighting::Shading> shading;
    if (const auto text = parsed.value("--shading")) {
        shading = parseShading(*text, "--shading");
    }
    double time = 0.0;
    if (const auto text = parsed.value("--time")) {
        time = parseNumber(*text, "--time");
    }
    lighting::DisplayTransform display;
    if (const auto text = parsed.value("--exposure")) {
        display.exposureEv = parseNumber(*text, "--exposure");
        if (display.exposureEv < -20.0 || display.exposureEv > 20.0) {
            throw UsageError("--exposure " + *text +
                             " is out of range; give stops from -20 to 20, e.g. --exposure 1");
        }
    }
    if (const auto text = parsed.value("--tonemap")) {
        display.toneMap =
            *lighting::findToneMap(choice(*text, "--tonemap", lighting::toneMapNames()));
    }
    const lighting::Term term = parseTerm(parsed);
    const std::string name =
        parsed.positionals().empty() ? std::string("four-spheres") : parsed.positionals()[0];
    const scene::ModelSceneOptions modelOptions{.fileLights = parsed.has("--file-lights")};
    SceneRequest request{scene::loadScene(name, modelOptions), {}, time, {}};
    request.size = size.value_or(request.scene.size);
    request.scene.display = display;
    request.scene.term = term;
    if (model) {
        model->applyTo(request.scene);
    }
    applySetOptions(parsed.values("--set"), request.scene);
    if (shading) {
        request.scene.overrideShading(*shading);
    }
    if (parsed.has("--preset")) {
        // After --model, so that the preset is the one of the model the picture shows.
        request.scene.applyPresets(request.scene.lights.ambient());
    }
    checkTermFor(request.scene, term); // after --model, which may bring a model file
    // After --model, so that a warning speaks of the models the picture shows.
    request.warnings = sceneWarnings(request.scene);
    return request;
}

std::optional<std::filesystem::path> parseSaveScene(const Arguments& parsed,
                                                    const std::string& command) {
    const auto text = parsed.value("--save-scene");
    if (!text) {
        return std::nullopt;
    }
    if (std::filesystem::path(*text).extension() != ".json") {
        throw UsageError(command + ": --save-scene '" + *text +
                         "' must end in .json; it writes a scene file");
    }
    return std::filesystem::path(*text);
}

} // namespace shadelab::cli
