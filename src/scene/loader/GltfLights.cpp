// SPDX-License-Identifier: MIT
// A glTF model's lights and camera (see GltfLights.h; the conversion is in
// docs/scene-format.md, "glTF models").

#include "scene/loader/GltfLights.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace shadelab::scene::loader {

void ModelLights::resolve(int objectIndex) {
    for (Pending& p : pending) {
        p.light.attachedTo = objectIndex + 1 + p.part;
        lights.push_back(p.light);
    }
    pending.clear();
    if (pendingCamera && !camera) {
        camera = pendingCamera;
        camera->part += objectIndex + 1;
    }
    pendingCamera.reset();
}

Light sceneLight(const geometry::GltfLight& g) {
    constexpr float pi = 3.14159265f;
    // glTF's candela (lux for a directional light) give an illuminance E = I / d^2; a
    // Lambertian surface of albedo rd then shows rd E / pi, and shadelab's lights give
    // rd Li att: so Li = colour I / pi with att = 1 / d^2.
    const glm::vec3 color = g.color * (g.intensity / pi);
    const glm::vec3 down{0.0f, 0.0f, -1.0f}; // a glTF light shines along its node's -z
    Light light;
    switch (g.type) {
    case geometry::GltfLightType::Directional:
        light = Light::directional(down, color);
        break;
    case geometry::GltfLightType::Point:
    case geometry::GltfLightType::Unknown: // never placed (GltfParts leaves it out)
        light = Light::point(glm::vec3(0.0f), color, {0.0f, 0.0f, 1.0f});
        break;
    case geometry::GltfLightType::Spot: {
        const float outer = std::clamp(g.outerConeRadians * 180.0f / pi, 0.5f, 89.5f);
        const float inner = std::clamp(g.innerConeRadians * 180.0f / pi, 0.0f, outer);
        light = Light::spot(glm::vec3(0.0f), down, inner, outer, color, {0.0f, 0.0f, 1.0f});
        break;
    }
    }
    light.localPosition = glm::vec3(0.0f);
    light.localDirection = down;
    return light;
}

void placeFileCamera(const ModelLights::Camera& camera, const std::vector<glm::mat4>& world,
                     Scene& scene) {
    const glm::mat4& m = world[static_cast<std::size_t>(camera.part)];
    CameraDesc desc = scene.camera.desc();
    desc.eye = glm::vec3(m * glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    const glm::vec3 forward = glm::mat3(m) * glm::vec3(0.0f, 0.0f, -1.0f);
    const glm::vec3 up = glm::mat3(m) * glm::vec3(0.0f, 1.0f, 0.0f);
    if (glm::length(forward) > 1e-6f && glm::length(up) > 1e-6f) {
        desc.target = desc.eye + glm::normalize(forward);
        desc.up = glm::normalize(up);
    }
    const geometry::GltfCamera& g = camera.camera;
    if (g.perspective && std::isfinite(g.yfovRadians) && g.yfovRadians > 0.0f) {
        desc.fovYDegrees = std::clamp(g.yfovRadians * 57.2957795f, 1.0f, 179.0f);
    }
    if (g.znear > 0.0f && std::isfinite(g.znear)) {
        desc.near = g.znear;
        desc.far = g.zfar > g.znear ? g.zfar : std::max(desc.far, 1000.0f * g.znear);
    }
    scene.camera.setDesc(desc);
}

} // namespace shadelab::scene::loader
