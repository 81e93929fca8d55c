// SPDX-License-Identifier: MIT
#include "figures/CellMaterials.h"

#include <stdexcept>

namespace shadelab::figures {

CellMaterials::CellMaterials(const scene::Scene& scene)
    : named_(scene.materials), ambient_(scene.lights.ambient()) {
    for (const scene::Object& object : scene.objects) {
        objects_.push_back(object.material);
    }
}

void CellMaterials::prepare(scene::Scene& scene, lighting::ModelId model, lighting::Shading shading,
                            const MaterialRecipe& recipe) const {
    if (scene.objects.size() != objects_.size()) {
        throw std::logic_error("CellMaterials: the scene's objects changed since it was made");
    }
    for (std::size_t i = 0; i < objects_.size(); ++i) {
        scene.objects[i].material = objects_[i];
    }
    scene.materials = named_;
    scene.overrideModel(model);
    scene.overrideShading(shading);
    if (recipe.preset) {
        scene.applyPresets(ambient_);
    } else {
        scene.lights.setAmbient(ambient_);
    }
    if (recipe.edit) {
        for (scene::Object& object : scene.objects) {
            recipe.edit(object.material);
        }
        for (auto& [name, material] : scene.materials) {
            recipe.edit(material.params);
        }
    }
}

} // namespace shadelab::figures
