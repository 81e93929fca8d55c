#include "scene/Scene.h"

namespace shadelab::scene {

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

} // namespace shadelab::scene
