#include "scene/Scene.h"

#include "lighting/Registry.h"

namespace shadelab::scene {

void Scene::overrideModel(lighting::ModelId model) {
    for (Object& object : objects) {
        object.material.model = model;
    }
    for (auto& [name, material] : materials) {
        material.model = model;
    }
}

void Scene::overrideShading(lighting::Shading shading) {
    for (Object& object : objects) {
        object.material.shading = shading;
    }
    for (auto& [name, material] : materials) {
        material.shading = shading;
    }
}

void Scene::applyPresets(const glm::vec3& ambientOtherwise) {
    for (Object& object : objects) {
        object.material = lighting::withPreset(object.material);
    }
    for (auto& [name, material] : materials) {
        material = lighting::withPreset(material);
    }
    std::optional<float> shared;
    bool agree = !objects.empty();
    for (const Object& object : objects) {
        const std::optional<float> own = lighting::model(object.material.model).preset.ambient;
        if (!own || (shared && *shared != *own)) {
            agree = false;
            break;
        }
        shared = own;
    }
    lights.setAmbient(agree ? glm::vec3(*shared) : ambientOtherwise);
}

} // namespace shadelab::scene
