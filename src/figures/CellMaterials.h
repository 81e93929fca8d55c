// SPDX-License-Identifier: MIT
#pragma once
// What a figure does to a scene before each cell: the cell's model and shading, then the
// model's preset (--preset), then the material options given (--h 40 ...). Every cell starts
// again from the scene's own materials and Ia, so one cell's preset cannot leak into the next.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "figures/MaterialOptions.h"
#include "lighting/Material.h"
#include "lighting/ModelFile.h"
#include "scene/Scene.h"

namespace shadelab::figures {

struct MaterialRecipe {
    bool preset = false; // --preset: lighting::Preset, Ia included where the model needs it
    MaterialEdit edit;   // the material options; empty: none
};

class CellMaterials {
public:
    // Remembers the scene's materials and ambient intensity as they are now.
    explicit CellMaterials(const scene::Scene& scene);

    // Restores them, then applies the model, the shading and the recipe to every material.
    // With `file`, the model is that model file's (Scene::overrideModelFile) instead.
    void prepare(scene::Scene& scene, lighting::ModelId model, lighting::Shading shading,
                 const MaterialRecipe& recipe,
                 const std::shared_ptr<const lighting::ModelFile>& file = nullptr) const;

private:
    scene::MaterialTable materials_;
    std::size_t objects_; // the scene's count, which prepare() checks
    glm::vec3 ambient_;
};

} // namespace shadelab::figures
