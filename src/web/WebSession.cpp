// SPDX-License-Identifier: MIT
#include "web/WebSession.h"

#include <algorithm>
#include <fstream>
#include <iterator>

#include "gl/Api.h"
#include "scene/SceneEdits.h"
#include "scene/SceneLoader.h"
#include "scene/loader/AssetReader.h"
#include "web/ModelScene.h"
#include "web/ParameterTable.h"

namespace shadelab::web {

WebSession::WebSession(int width, int height, const std::string& initial)
    : context_(width, height), renderer_(std::make_unique<render::Renderer>()),
      controller_(scene::CameraDesc{}) {
    // Full detail, as `shadelab render` draws (LOD would change the triangles the comparison
    // with the native picture sees); instancing changes no pixel and saves draw calls.
    renderer_->setOptions({.instancing = true});
    target_.resize(width, height);
    // The scene the page opens with is loaded once; one that waits for an image, or is not
    // a built-in, leaves four-spheres for the page to go on from.
    if (initial != "four-spheres" && !load(initial)) {
        return;
    }
    needed_.clear();
    if (const auto failure = load("four-spheres")) {
        throw std::runtime_error(*failure);
    }
}

std::optional<std::string> WebSession::load(const std::string& pathOrName) {
    needed_.clear();
    try {
        adopt(std::make_unique<scene::Scene>(scene::loadScene(pathOrName)), pathOrName);
        return std::nullopt;
    } catch (const scene::loader::AssetNotFetched& missing) {
        return waitFor(pathOrName, missing.path());
    } catch (const std::exception& error) {
        return std::string(error.what());
    }
}

// A scene that names a built-in image not fetched yet: every such image its file names is
// asked for at once, so the page fetches them together and loads it once more.
std::optional<std::string> WebSession::waitFor(const std::string& pathOrName,
                                               const std::string& first) {
    std::string text;
    for (const scene::BuiltinScene& builtin : scene::builtinScenes()) {
        if (builtin.name == pathOrName) {
            text = builtin.json;
        }
    }
    if (text.empty()) {
        std::ifstream in(pathOrName, std::ios::binary);
        text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    needed_ = scene::loader::lazyAssetsMissing(text);
    if (std::find(needed_.begin(), needed_.end(), first) == needed_.end()) {
        needed_.push_back(first);
    }
    std::string names;
    for (const std::string& name : needed_) {
        names += (names.empty() ? "" : ", ") + name;
    }
    return "the scene waits for the built-in images " + names;
}

std::optional<std::string> WebSession::loadModel(const std::string& path) {
    try {
        adopt(std::make_unique<scene::Scene>(loadModelScene(path)), path);
        return std::nullopt;
    } catch (const std::exception& error) {
        return std::string(error.what());
    }
}

void WebSession::adopt(std::unique_ptr<scene::Scene> next, const std::string& name) {
    scene_ = std::move(next);
    sceneName_ = name;
    animated_ = false;
    for (const scene::Object& object : scene_->objects) {
        animated_ = animated_ || object.transform.isDynamic();
    }
    clock_.time = 0.0;
    loadedMaterials_ = scene_->materials;
    loadedObjectMaterials_.clear();
    for (const scene::Object& object : scene_->objects) {
        loadedObjectMaterials_.push_back(object.material);
    }
    loadedAmbient_ = scene_->lights.ambient();
    controller_.reset(scene_->camera.desc());
    pick_.reset();
    // Another scene's objects: nothing selected, nothing of its own, nothing to undo.
    selected_ = -1;
    own_.clear();
    named_.clear();
    history_.clear();
    rebuildMaterials();
}

lighting::ModelId WebSession::activeModel() const {
    if (selected_ >= 0) {
        return scene_->materialOf(static_cast<std::size_t>(selected_)).model;
    }
    return sceneModel();
}

lighting::ModelId WebSession::sceneModel() const {
    if (choices_.model) {
        return *choices_.model;
    }
    for (const scene::Object& object : scene_->objects) {
        if (object.mesh) {
            return scene_->materialOf(object).model;
        }
    }
    return lighting::defaultModel();
}

void WebSession::choose(const Choices& choices) {
    choices_ = choices;
    rebuildMaterials();
}

// From the materials as loaded, in `render`'s order: --model, --shading, --preset; then the
// sliders, on every material of the active model.
void WebSession::rebuildMaterials() {
    // The table as loaded: every object's material, and which objects share one, at once.
    scene_->materials = loadedMaterials_;
    for (std::size_t i = 0; i < scene_->objects.size() && i < loadedObjectMaterials_.size(); ++i) {
        scene_->objects[i].material = loadedObjectMaterials_[i];
    }
    scene_->lights.setAmbient(loadedAmbient_);
    if (choices_.model) {
        scene_->overrideModel(*choices_.model);
    }
    if (choices_.modelFile) {
        scene_->overrideModelFile(choices_.modelFile);
        applyFileValues();
    }
    if (choices_.shading) {
        scene_->overrideShading(*choices_.shading);
    }
    if (choices_.preset) {
        scene_->applyPresets(loadedAmbient_);
    }
    const lighting::ModelId active = sceneModel();
    const auto parameters = parametersOf(lighting::model(active));
    // Each material of the table once, so a shared one is one upload (render/MaterialBuffers.h).
    scene_->changeEveryMaterial([&](lighting::Material& m) {
        if (m.model != active || m.file) {
            return; // a model file's parameters are the editor's (applyFileValues)
        }
        for (const lighting::Parameter* p : parameters) {
            const auto value = choices_.values.find(std::string(p->key));
            if (value == choices_.values.end() || value->second.empty()) {
                continue;
            }
            const std::vector<float>& v = value->second;
            lighting::setValue(*p, m,
                               v.size() >= 3 ? glm::vec3(v[0], v[1], v[2]) : glm::vec3(v[0]));
        }
    });
    // A named material edited for all who wear it keeps its values through the choices above
    // (its id is the loaded table's, so it names the same entry), and an object edited alone
    // keeps its own material through all of them.
    for (const auto& [id, material] : named_) {
        scene::setSharedMaterial(*scene_, id, material);
    }
    for (const auto& [index, material] : own_) {
        scene::setObjectMaterial(*scene_, index, material);
    }
    scene_->display = choices_.display;
}

void WebSession::applyFileValues() {
    const lighting::ModelFile& file = *choices_.modelFile;
    const auto setAll = [&](lighting::Material& m) {
        for (const auto& [name, value] : choices_.fileValues) {
            if (const std::optional<std::size_t> i = file.indexOf(name); i && m.file) {
                lighting::setModelFileValue(m, *i, value);
            }
        }
    };
    scene_->changeEveryMaterial(setAll);
}

void WebSession::useModelFile(std::shared_ptr<const lighting::ModelFile> file) {
    const Choices before = choices_;
    choices_.modelFile = file;
    choices_.fileValues.clear();
    for (const auto& [name, value] : before.fileValues) {
        const lighting::ModelParameter* p = file ? file->find(name) : nullptr;
        if (p && lighting::modelValueProblem(*p, value).empty()) {
            choices_.fileValues[name] = value;
        }
    }
    rebuildMaterials();
    try {
        // Every program the scene needs, in every variant a frame uses (shadows, textures).
        render::renderOffscreen(*renderer_, *scene_, {16, 16}, clock_.time);
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
    } catch (...) {
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        choices_ = before;
        rebuildMaterials();
        throw;
    }
}

bool WebSession::setModelFileValue(const std::string& name, const glm::vec3& value) {
    const lighting::ModelParameter* p =
        choices_.modelFile ? choices_.modelFile->find(name) : nullptr;
    if (!p || !lighting::modelValueProblem(*p, value).empty()) {
        return false;
    }
    choices_.fileValues[name] = value;
    rebuildMaterials();
    return true;
}

std::vector<float> WebSession::valueOf(const std::string& key) const {
    const lighting::ModelId active = activeModel();
    for (const scene::Object& object : scene_->objects) {
        // The selected object's own values, else the first object's of the active model.
        if (selected_ >= 0 && &object != &scene_->objects[static_cast<std::size_t>(selected_)]) {
            continue;
        }
        if (!object.mesh || scene_->materialOf(object).model != active) {
            continue;
        }
        for (const lighting::Parameter* p : parametersOf(lighting::model(active))) {
            if (p->key != key) {
                continue;
            }
            const glm::vec3 v = lighting::valueOf(*p, scene_->materialOf(object));
            if (p->kind == lighting::ParameterKind::Colour) {
                return {v.r, v.g, v.b};
            }
            return {v.x};
        }
    }
    return {};
}

glm::vec3 WebSession::lightVector() const {
    const auto& lights = scene_->lights.lights();
    if (lights.empty()) {
        return glm::vec3(0.0f);
    }
    const scene::Light& light = lights.front();
    return light.type == scene::LightType::Directional ? light.direction : light.position;
}

void WebSession::setLightVector(const glm::vec3& value) {
    if (scene_->lights.lights().empty()) {
        return;
    }
    if (scene_->lights.lights().front().type == scene::LightType::Directional) {
        turnLight(0, value, "light 0 direction");
    } else {
        moveLight(0, value, "light 0 position");
    }
}

void WebSession::toggleFlashlight() {
    const auto& lights = scene_->lights.lights();
    for (std::size_t i = 0; i < lights.size(); ++i) {
        if (lights[i].type == scene::LightType::Flashlight) {
            scene::Light light = lights[i];
            light.enabled = !light.enabled;
            scene_->lights.set(i, light);
            return;
        }
    }
    scene::Light flashlight;
    flashlight.type = scene::LightType::Flashlight;
    scene_->lights.add(flashlight);
    scene_->carryFlashlights();
}

void WebSession::toggleSkyAnchor() {
    render::SkyAnchor anchor = renderer_->skyAnchor();
    anchor.anchored = !anchor.anchored;
    renderer_->setSkyAnchor(anchor);
}

void WebSession::setLevelOfDetail(bool on) {
    render::RendererOptions options = renderer_->options();
    options.levelOfDetail = on;
    renderer_->setOptions(options);
}

void WebSession::setSurfaceMaps(bool on) {
    render::RendererOptions options = renderer_->options();
    options.surfaceMaps = on;
    renderer_->setOptions(options);
}

void WebSession::resize(int width, int height) {
    context_.resize(width, height);
    target_.resize(width, height);
}

void WebSession::frame(double dtSeconds, double scale) {
    controller_.update(dtSeconds, scene_->camera);
    if (animated_ && clock_.playing) {
        clock_.time += dtSeconds * clock_.speed;
    }
    if (animated_) {
        // The lights carried by moving objects (a firefly, the sun) go with them.
        scene_->placeAttachedLights(scene_->worldMatrices(clock_.time));
    }
    if (scale < 1.0) {
        moving_.render(*renderer_, *scene_, target_, clock_.time, scale);
        drawnWidth_ = moving_.width();
        drawnHeight_ = moving_.height();
        return;
    }
    renderer_->render(*scene_, target_, clock_.time);
    drawnWidth_ = target_.width();
    drawnHeight_ = target_.height();
}

std::optional<render::PickHit> WebSession::pick(int x, int y) {
    if (!pick_) {
        pick_ = std::make_unique<render::PickPass>(renderer_->meshes());
    }
    const scene::ImageSize size{target_.width(), target_.height()};
    pick_->draw(*scene_, scene::frameOf(*scene_, size.aspectRatio(), clock_.time), size);
    const std::optional<render::PickHit> hit = pick_->at(x, y);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return hit;
}

} // namespace shadelab::web
