// SPDX-License-Identifier: MIT
#include "web/ModelScene.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <nlohmann/json.hpp>

#include "scene/SceneLoader.h"

namespace shadelab::web {

scene::Scene loadModelScene(const std::string& modelPath) {
    const std::filesystem::path model(modelPath);
    const std::string stem = model.stem().string();
    const nlohmann::json wrapper{
        {"format", 1},
        {"name", stem},
        {"background", {0.08, 0.09, 0.12}},
        {"ambient", 0.25},
        {"camera", {{"eye", {0, 0, 5}}, {"target", {0, 0, 0}}, {"fovY", 40}}},
        {"lights",
         {{{"type", "directional"}, {"direction", {-0.5, -0.7, -0.6}}, {"color", {1, 0.96, 0.9}}},
          {{"type", "directional"}, {"direction", {0.7, -0.2, 0.5}}, {"color", 0.35}}}},
        {"objects", {{{"name", stem}, {"mesh", {{"file", model.filename().string()}}}}}}};
    const std::filesystem::path scenePath = model.parent_path() / (stem + ".scene.json");
    {
        std::ofstream out(scenePath, std::ios::binary);
        out << wrapper.dump(2);
    }
    scene::Scene scene = scene::loadSceneFile(scenePath);
    frameObjects(scene);
    return scene;
}

void frameObjects(scene::Scene& scene) {
    glm::vec3 low(std::numeric_limits<float>::max()), high(-std::numeric_limits<float>::max());
    const std::vector<glm::mat4> world = scene.worldMatrices(0.0);
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        if (!scene.objects[i].mesh) {
            continue;
        }
        for (const geometry::Vertex& v : scene.objects[i].mesh->vertices) {
            const glm::vec3 p = glm::vec3(world[i] * glm::vec4(v.position, 1.0f));
            low = glm::min(low, p);
            high = glm::max(high, p);
        }
    }
    if (low.x > high.x) {
        return; // nothing drawn: the file's camera stays
    }
    const glm::vec3 centre = 0.5f * (low + high);
    const float radius = std::max(0.5f * glm::length(high - low), 1e-3f);
    scene::CameraDesc desc = scene.camera.desc();
    // The bounding sphere fits the narrower of the two fields of view (16:9 is wider).
    const float distance = 1.1f * radius / std::sin(glm::radians(desc.fovYDegrees) / 2.0f);
    desc.target = centre;
    desc.eye = centre + distance * glm::normalize(glm::vec3(0.45f, 0.35f, 1.0f));
    desc.up = {0.0f, 1.0f, 0.0f};
    desc.near = std::max(distance - 2.0f * radius, distance * 0.01f);
    desc.far = distance + 4.0f * radius;
    scene.camera.setDesc(desc);
}

} // namespace shadelab::web
