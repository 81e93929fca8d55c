// SPDX-License-Identifier: MIT
#include "scene/Scene.h"

#include "lighting/Registry.h"

namespace shadelab::scene {

std::vector<glm::mat4> Scene::worldMatrices(double timeSeconds) const {
    std::vector<glm::mat4> world;
    world.reserve(objects.size());
    for (const Object& object : objects) {
        glm::mat4 own = object.transform.matrix(timeSeconds);
        if (!object.placement.isIdentity()) {
            own = object.placement.before() * own * object.placement.after();
        }
        // Depth-first order puts every parent before its children.
        world.push_back(object.parent >= 0 ? world[static_cast<std::size_t>(object.parent)] * own
                                           : own);
    }
    return world;
}

bool Scene::castsShadows() const {
    for (const Light& light : lights.lights()) {
        if (light.enabled && light.castsShadows) {
            return true;
        }
    }
    return false;
}

int Scene::objectIndex(const std::string& objectName) const {
    for (std::size_t i = 0; i < objects.size(); ++i) {
        if (!objectName.empty() && objects[i].name == objectName) {
            return static_cast<int>(i);
        }
    }
    return -1;
}

void Scene::overrideModel(lighting::ModelId model) {
    for (Object& object : objects) {
        object.material.model = model;
    }
    for (auto& [name, material] : materials) {
        material.params.model = model;
    }
}

void Scene::overrideShading(lighting::Shading shading) {
    for (Object& object : objects) {
        object.material.shading = shading;
    }
    for (auto& [name, material] : materials) {
        material.params.shading = shading;
    }
}

void Scene::applyPresets(const glm::vec3& ambientOtherwise) {
    for (Object& object : objects) {
        object.material = lighting::withPreset(object.material);
    }
    for (auto& [name, material] : materials) {
        material.params = lighting::withPreset(material.params);
    }
    const std::optional<float> shared = sharedPresetAmbient();
    lights.setAmbient(shared ? glm::vec3(*shared) : ambientOtherwise);
}

std::optional<float> Scene::sharedPresetAmbient() const {
    std::optional<float> shared;
    for (const Object& object : objects) {
        const std::optional<float> own = lighting::model(object.material.model).preset.ambient;
        if (!own || (shared && *shared != *own)) {
            return std::nullopt;
        }
        shared = own;
    }
    return shared; // none for a scene without objects
}

} // namespace shadelab::scene
