// SPDX-License-Identifier: MIT
#include "scene/Scene.h"

#include "lighting/ModelFile.h"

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

std::vector<MaterialId> Scene::materialsHeld() const {
    std::vector<bool> held(materials.size(), false);
    for (const MaterialId id : materials.namedIds()) {
        held[id] = true;
    }
    for (const Object& object : objects) {
        held[object.material] = true;
    }
    std::vector<MaterialId> ids;
    for (MaterialId id = 0; id < materials.size(); ++id) {
        if (held[id]) {
            ids.push_back(id);
        }
    }
    return ids;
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

void Scene::changeEveryMaterial(const std::function<void(lighting::Material&)>& change) {
    materials.changeEach(change);
}

void Scene::overrideModel(lighting::ModelId model) {
    // A built-in model replaces a model file's too.
    changeEveryMaterial([model](lighting::Material& m) {
        lighting::useModelFile(m, nullptr);
        m.model = model;
    });
}

void Scene::overrideModelFile(const std::shared_ptr<const lighting::ModelFile>& file) {
    changeEveryMaterial([&file](lighting::Material& m) { lighting::useModelFileKeeping(m, file); });
}

void Scene::overrideShading(lighting::Shading shading) {
    changeEveryMaterial([shading](lighting::Material& m) { m.shading = shading; });
}

void Scene::applyPresets(const glm::vec3& ambientOtherwise) {
    changeEveryMaterial([](lighting::Material& m) { m = lighting::withPreset(m); });
    const std::optional<float> shared = sharedPresetAmbient();
    lights.setAmbient(shared ? glm::vec3(*shared) : ambientOtherwise);
}

std::optional<float> Scene::sharedPresetAmbient() const {
    std::optional<float> shared;
    for (const Object& object : objects) {
        const std::optional<float> own = lighting::model(materialOf(object).model).preset.ambient;
        if (!own || (shared && *shared != *own)) {
            return std::nullopt;
        }
        shared = own;
    }
    return shared; // none for a scene without objects
}

} // namespace shadelab::scene
