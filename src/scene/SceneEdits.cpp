// SPDX-License-Identifier: MIT
#include "scene/SceneEdits.h"

#include <algorithm>
#include <memory>
#include <optional>
#include <string>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>
#include <glm/vec4.hpp>

#include "geometry/Plants.h"
#include "geometry/Random.h"
#include "lighting/ModelFile.h"
#include "lighting/Registry.h"

namespace shadelab::scene {

std::size_t plantAt(Scene& scene, const glm::vec3& ground, std::uint32_t seed) {
    geometry::Random random(seed);
    const std::uint32_t treeSeed = static_cast<std::uint32_t>(random.integer(1, 1000000));
    const float size = random.between(0.8, 1.6); // the tree is 2 tall: height 2 * size
    const float turn = random.between(0.0, 360.0);

    Object plant;
    int number = 1;
    while (scene.objectIndex("planted-" + std::to_string(number)) >= 0) {
        ++number; // names stay unique, as the format requires
    }
    plant.name = "planted-" + std::to_string(number);
    plant.mesh = std::make_shared<const geometry::MeshData>(geometry::makeTree({treeSeed}));
    plant.meshLabel = "tree seed " + std::to_string(treeSeed);
    if (const std::optional<MaterialId> named = scene.materials.find("plant")) {
        plant.material = *named; // shared, so an edit of "plant" reaches the new tree too
    } else {
        SurfaceMaterial leaf;
        leaf.params.model = lighting::findModel("lambert").value_or(leaf.params.model);
        leaf.params.rd = {0.2f, 0.45f, 0.15f};
        plant.material = scene.materials.add(std::move(leaf));
    }
    // The tree stands on y = -1 of its own space: lift it by its scale to stand on `ground`.
    plant.transform.add(std::make_unique<Translate>(ground + glm::vec3(0.0f, size, 0.0f)));
    plant.transform.add(std::make_unique<Rotate>(glm::vec3(0.0f, 1.0f, 0.0f), turn));
    plant.transform.add(std::make_unique<Scale>(glm::vec3(size)));
    scene.objects.push_back(std::move(plant));
    return scene.objects.size() - 1;
}

std::size_t usersOf(const Scene& scene, MaterialId id) {
    return static_cast<std::size_t>(
        std::count_if(scene.objects.begin(), scene.objects.end(),
                      [id](const Object& object) { return object.material == id; }));
}

MaterialId ownMaterial(Scene& scene, std::size_t index) {
    Object& object = scene.objects.at(index);
    const MaterialId held = object.material;
    if (held != defaultMaterial && !scene.materials.isNamed(held) && usersOf(scene, held) == 1) {
        return held;
    }
    object.material = scene.materials.add(scene.materials[held]);
    return object.material;
}

SurfaceMaterial& ownSurface(Scene& scene, std::size_t index) {
    return scene.materials.edit(ownMaterial(scene, index));
}

void setObjectMaterial(Scene& scene, std::size_t index, const lighting::Material& material) {
    if (scene.materialOf(index) == material) {
        return;
    }
    scene.materials.edit(ownMaterial(scene, index)).params = material;
}

void setSharedMaterial(Scene& scene, MaterialId id, const lighting::Material& material) {
    if (scene.materials[id].params == material) {
        return;
    }
    scene.materials.edit(id).params = material;
}

std::size_t subtreeSize(const Scene& scene, std::size_t index) {
    std::size_t end = index + 1;
    // Depth first: the subtree runs on while each object's parent lies inside it.
    while (end < scene.objects.size() && scene.objects[end].parent >= static_cast<int>(index)) {
        ++end;
    }
    return end - index;
}

void removeObject(Scene& scene, std::size_t index) {
    const std::size_t count = subtreeSize(scene, index);
    const int first = static_cast<int>(index), last = static_cast<int>(index + count) - 1;
    scene.objects.erase(scene.objects.begin() + static_cast<std::ptrdiff_t>(index),
                        scene.objects.begin() + static_cast<std::ptrdiff_t>(index + count));
    for (Object& object : scene.objects) {
        if (object.parent > last) {
            object.parent -= static_cast<int>(count);
        }
    }
    for (std::size_t i = 0; i < scene.lights.lights().size(); ++i) {
        Light light = scene.lights.lights()[i];
        if (light.attachedTo >= first && light.attachedTo <= last) {
            light.attachedTo = -1; // it stays where its carrier was last seen
        } else if (light.attachedTo > last) {
            light.attachedTo -= static_cast<int>(count);
        } else {
            continue;
        }
        scene.lights.set(i, light);
    }
}

lighting::Material withModel(const lighting::Material& material, lighting::ModelId model) {
    lighting::Material changed = material;
    lighting::useModelFile(changed, nullptr);
    changed.model = model;
    return lighting::withPreset(changed);
}

namespace {

// The world matrix of the object that carries `light`, if one does.
std::optional<glm::mat4> carrier(const Scene& scene, const Light& light, double timeSeconds) {
    if (light.attachedTo < 0 ||
        static_cast<std::size_t>(light.attachedTo) >= scene.objects.size()) {
        return std::nullopt;
    }
    return scene.worldMatrices(timeSeconds)[static_cast<std::size_t>(light.attachedTo)];
}

} // namespace

void moveLight(Scene& scene, double timeSeconds, std::size_t index, const glm::vec3& position) {
    Light light = scene.lights.lights().at(index);
    if (light.type != LightType::Point && light.type != LightType::Spot) {
        return;
    }
    light.position = position;
    if (const std::optional<glm::mat4> world = carrier(scene, light, timeSeconds)) {
        // Its object carries it on from there: the same place in the object's own space.
        light.localPosition = glm::vec3(glm::inverse(*world) * glm::vec4(position, 1.0f));
    }
    scene.lights.set(index, light);
}

void turnLight(Scene& scene, double timeSeconds, std::size_t index, const glm::vec3& direction) {
    Light light = scene.lights.lights().at(index);
    const bool turns = light.type == LightType::Directional || light.type == LightType::Spot;
    if (!turns || glm::length(direction) == 0.0f) {
        return;
    }
    light.direction = direction;
    if (const std::optional<glm::mat4> world = carrier(scene, light, timeSeconds)) {
        light.localDirection = glm::normalize(glm::inverse(glm::mat3(*world)) * direction);
    }
    scene.lights.set(index, light);
}

void setEnvironmentLight(Scene& scene, const EnvironmentLight& light) {
    if (scene.sky) {
        scene.environmentLight = light;
    }
}

} // namespace shadelab::scene
