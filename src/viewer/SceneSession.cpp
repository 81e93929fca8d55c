// SPDX-License-Identifier: MIT
#include "viewer/SceneSession.h"

#include <functional>

#include <algorithm>
#include <exception>
#include <set>
#include <tuple>
#include <utility>

#include "lighting/Registry.h"
#include "render/ShaderSources.h"
#include "scene/SceneEdits.h"
#include "scene/SceneLoader.h"

namespace shadelab::viewer {

void SceneOverrides::applyTo(scene::Scene& scene) const {
    if (model) {
        scene.overrideModel(*model);
    }
    if (modelFile) {
        scene.overrideModelFile(modelFile);
    }
    if (shading) {
        scene.overrideShading(*shading);
    }
    if (preset) {
        scene.applyPresets(scene.lights.ambient());
    }
    scene.term = term;
}

SceneSession::SceneSession(scene::Scene initial, SceneOverrides overrides,
                           std::filesystem::path shaderDirectory)
    : overrides_(overrides), shaderDirectory_(std::move(shaderDirectory)),
      scene_(std::make_unique<scene::Scene>(std::move(initial))),
      renderer_(std::make_unique<render::Renderer>()) {
    // Interactive frames may use coarser meshes far away; headless renders stay full detail.
    renderer_->setOptions({.levelOfDetail = true, .instancing = true});
    for (const scene::BuiltinScene& builtin : scene::builtinScenes()) {
        sceneNames_.emplace_back(builtin.name);
    }
    if (scene_->sourceFile) {
        sceneNames_.push_back(scene_->sourceFile->string());
    }
    fileAmbient_ = scene_->lights.ambient();
    overrides_.applyTo(*scene_);
    notePresetAmbient();
    prepare(*renderer_, *scene_); // a broken built-in shader is fatal here: nothing good to keep
}

void SceneSession::prepare(render::Renderer& renderer, const scene::Scene& scene) {
    std::set<std::tuple<lighting::ModelId, lighting::Shading, bool, const lighting::ModelFile*>>
        needed;
    for (const scene::Object& object : scene.objects) {
        const scene::SurfaceMaterial& surface = scene.surfaceOf(object);
        const lighting::Material& m = surface.params;
        const bool textured = static_cast<bool>(surface.texture);
        if (needed.emplace(m.model, m.shading, textured, m.file.get()).second) {
            renderer.programs().get(m,
                                    render::shaderVariantOf(renderer.teachingMistakes(), textured));
        }
    }
}

Failure SceneSession::changeEverywhere(const std::function<void(lighting::Material&)>& change) {
    for (const scene::Object& object : scene_->objects) {
        lighting::Material material = scene_->materialOf(object);
        change(material);
        if (Failure failure = compiles(material, object)) {
            return failure;
        }
    }
    // Every program compiled: each material of the table changes once, shared ones for all.
    scene_->changeEveryMaterial(change);
    return std::nullopt;
}

Failure SceneSession::compiles(const lighting::Material& material, const scene::Object& object) {
    try {
        // After a reload the programs come from disk, where a model's GLSL may not compile.
        const bool textured = static_cast<bool>(scene_->surfaceOf(object).texture);
        renderer_->programs().get(material,
                                  render::shaderVariantOf(renderer_->teachingMistakes(), textured));
    } catch (const std::exception& e) {
        return std::string(e.what());
    }
    return std::nullopt;
}

void SceneSession::toggleFlashlight() {
    scene::LightSet& lights = scene_->lights;
    bool found = false;
    for (std::size_t i = 0; i < lights.lights().size(); ++i) {
        scene::Light light = lights.lights()[i];
        if (light.type == scene::LightType::Flashlight) {
            light.enabled = !light.enabled;
            lights.set(i, light);
            found = true;
        }
    }
    if (!found && lights.lights().size() < scene::maxLights) {
        lights.add(scene::Light::flashlight());
        scene_->carryFlashlights(); // places it at the eye at once, and from now on
    }
}

void SceneSession::notePresetAmbient() {
    // After --preset the scene's Ia is a preset's exactly when it differs from the file's.
    presetAmbient_ = overrides_.preset && scene_ && scene_->lights.ambient() != fileAmbient_;
}

Failure SceneSession::setModelEverywhere(lighting::ModelId model) {
    if (Failure failure =
            changeEverywhere([model](lighting::Material& m) { m = scene::withModel(m, model); })) {
        return failure;
    }
    settleAmbient();
    return std::nullopt;
}

Failure SceneSession::setModel(std::size_t objectIndex, lighting::ModelId model) {
    const lighting::Material material = scene::withModel(scene_->materialOf(objectIndex), model);
    if (Failure failure = setMaterial(objectIndex, material)) {
        return failure;
    }
    settleAmbient();
    return std::nullopt;
}

void SceneSession::settleAmbient() {
    if (const std::optional<float> shared = scene_->sharedPresetAmbient()) {
        scene_->lights.setAmbient(glm::vec3(*shared));
        presetAmbient_ = true;
    } else if (presetAmbient_) {
        scene_->lights.setAmbient(fileAmbient_);
        presetAmbient_ = false;
    }
}

Failure SceneSession::setShadingEverywhere(lighting::Shading shading) {
    return changeEverywhere([shading](lighting::Material& m) { m.shading = shading; });
}

void SceneSession::setTerm(lighting::Term term) {
    overrides_.term = term;
    scene_->term = term;
}

Failure SceneSession::setMaterial(std::size_t objectIndex, const lighting::Material& material) {
    if (Failure failure = compiles(material, scene_->objects.at(objectIndex))) {
        return failure;
    }
    scene::setObjectMaterial(*scene_, objectIndex, material); // its own copy, if it shared one
    return std::nullopt;
}

Failure SceneSession::setSharedMaterial(scene::MaterialId id, const lighting::Material& material) {
    if (id >= scene_->materials.size()) {
        return "there is no material " + std::to_string(id);
    }
    for (const scene::Object& object : scene_->objects) {
        if (object.material != id) {
            continue;
        }
        if (Failure failure = compiles(material, object)) {
            return failure;
        }
    }
    scene::setSharedMaterial(*scene_, id, material);
    return std::nullopt;
}

std::vector<std::shared_ptr<const lighting::ModelFile>> SceneSession::modelFiles() const {
    std::vector<std::shared_ptr<const lighting::ModelFile>> files;
    const auto note = [&files](const lighting::Material& m) {
        if (m.file && std::find(files.begin(), files.end(), m.file) == files.end()) {
            files.push_back(m.file);
        }
    };
    for (const scene::MaterialId id : scene_->materialsHeld()) {
        note(scene_->materials[id].params);
    }
    return files;
}

bool carryOver(lighting::Material& m, const lighting::ModelFile* old,
               const std::shared_ptr<const lighting::ModelFile>& next) {
    if (m.file.get() != old || old == nullptr) {
        return false;
    }
    const lighting::Material before = m;
    lighting::useModelFile(m, next);
    for (std::size_t i = 0; i < next->parameters.size(); ++i) {
        const lighting::ModelParameter& p = next->parameters[i];
        const std::optional<std::size_t> j = old->indexOf(p.name);
        if (!j || old->parameters[*j].type != p.type) {
            continue;
        }
        // A value still at the old default was never set: it follows the file's new default.
        const glm::vec3 value = lighting::modelFileValue(before, *j);
        if (value != old->parameters[*j].defaultValue &&
            lighting::modelValueProblem(p, value).empty()) {
            lighting::setModelFileValue(m, i, value);
        }
    }
    return true;
}

Failure SceneSession::replaceModelFile(const lighting::ModelFile* old,
                                       std::shared_ptr<const lighting::ModelFile> next) {
    try {
        for (const scene::Object& object : scene_->objects) {
            const scene::SurfaceMaterial& surface = scene_->surfaceOf(object);
            lighting::Material material = surface.params;
            if (carryOver(material, old, next)) {
                const bool textured = static_cast<bool>(surface.texture);
                renderer_->programs().get(
                    material, render::shaderVariantOf(renderer_->teachingMistakes(), textured));
            }
        }
    } catch (const std::exception& e) {
        return std::string(e.what());
    }
    // Every program compiled: only now does anything on screen change.
    scene_->changeEveryMaterial([&](lighting::Material& m) { carryOver(m, old, next); });
    if (overrides_.modelFile.get() == old) {
        overrides_.modelFile = next;
    }
    return std::nullopt;
}

Failure SceneSession::adopt(scene::Scene next) {
    const glm::vec3 ambient = next.lights.ambient();
    try {
        overrides_.applyTo(next);
        prepare(*renderer_, next);
    } catch (const std::exception& e) {
        return std::string(e.what());
    }
    fileAmbient_ = ambient;
    // A new object, not an assignment into the old one, so no program can mistake the new
    // camera for the one it observed (their addresses differ).
    scene_ = std::make_unique<scene::Scene>(std::move(next));
    notePresetAmbient();
    ++generation_;
    return std::nullopt;
}

Failure SceneSession::load(const std::string& pathOrName) {
    try {
        return adopt(scene::loadScene(pathOrName));
    } catch (const std::exception& e) {
        return std::string(e.what());
    }
}

Failure SceneSession::loadNextBuiltin() {
    const auto& builtins = scene::builtinScenes();
    if (builtins.empty()) {
        return std::string("there are no built-in scenes");
    }
    const auto current = std::find_if(builtins.begin(), builtins.end(),
                                      [&](const auto& b) { return b.name == scene_->name; });
    // From a scene file (not built in), Tab starts at the first built-in scene.
    const std::size_t index =
        current == builtins.end()
            ? 0
            : (static_cast<std::size_t>(current - builtins.begin()) + 1) % builtins.size();
    try {
        return adopt(scene::loadBuiltinScene(builtins[index].name));
    } catch (const std::exception& e) {
        return std::string(e.what());
    }
}

std::optional<std::filesystem::path> SceneSession::builtinSceneFolder() const {
    const std::filesystem::path folder = shaderDirectory_.parent_path() / "scenes";
    std::error_code error;
    return std::filesystem::is_directory(folder, error) ? std::optional(folder) : std::nullopt;
}

std::filesystem::path SceneSession::reloadSource() const {
    if (scene_->sourceFile) {
        return *scene_->sourceFile;
    }
    if (scene_->madeSource) {
        return scene_->madeSource->model;
    }
    // A built-in scene is compiled from the repository's scenes/NAME.json beside shaders/;
    // reading that file lets F5 show edits to it without rebuilding.
    const std::optional<std::filesystem::path> folder = builtinSceneFolder();
    if (!folder) {
        return {};
    }
    const std::filesystem::path candidate = *folder / (scene_->name + ".json");
    std::error_code error;
    return std::filesystem::is_regular_file(candidate, error) ? candidate : std::filesystem::path();
}

Failure SceneSession::reload() {
    try {
        const std::filesystem::path source = reloadSource();
        const auto& made = scene_->madeSource; // a model file opened alone: made from it again
        scene::Scene next = made ? scene::loadModelScene(made->model, {made->fileLights})
                            : source.empty() ? scene::loadBuiltinScene(scene_->name)
                                             : scene::loadSceneFile(source);
        const glm::vec3 ambient = next.lights.ambient();
        overrides_.applyTo(next);
        next.camera.setDesc(scene_->camera.desc());
        auto renderer =
            std::make_unique<render::Renderer>(render::directoryShaderSources(shaderDirectory_));
        renderer->setTeachingMistakes(renderer_->teachingMistakes());
        renderer->setOptions(renderer_->options());
        prepare(*renderer, next);
        // Everything worked: only now does anything on screen change.
        scene_ = std::make_unique<scene::Scene>(std::move(next));
        renderer_ = std::move(renderer);
        fileAmbient_ = ambient;
        notePresetAmbient();
        usesDiskShaders_ = true;
        return std::nullopt;
    } catch (const std::exception& e) {
        return std::string(e.what());
    }
}

} // namespace shadelab::viewer
