// SPDX-License-Identifier: MIT
#include "figures/CellMaterials.h"

#include <stdexcept>

namespace shadelab::figures {

CellMaterials::CellMaterials(const scene::Scene& scene)
    : materials_(scene.materials), objects_(scene.objects.size()),
      ambient_(scene.lights.ambient()) {}

void CellMaterials::prepare(scene::Scene& scene, lighting::ModelId model, lighting::Shading shading,
                            const MaterialRecipe& recipe,
                            const std::shared_ptr<const lighting::ModelFile>& file) const {
    if (scene.objects.size() != objects_) {
        throw std::logic_error("CellMaterials: the scene's objects changed since it was made");
    }
    // The table as the scene was made, every entry and so every object's material at once.
    scene.materials = materials_;
    scene.overrideModel(model);
    if (file) {
        scene.overrideModelFile(file);
    }
    scene.overrideShading(shading);
    if (recipe.preset) {
        scene.applyPresets(ambient_);
    } else {
        scene.lights.setAmbient(ambient_);
    }
    if (recipe.edit) {
        scene.changeEveryMaterial(recipe.edit);
    }
}

} // namespace shadelab::figures
