// SPDX-License-Identifier: MIT
#pragma once
// A glTF model's KHR_lights_punctual lights and its first camera, for an object whose mesh says
// "useFileLights": true (docs/scene-format.md, "glTF models"). Each light is carried by the
// node object that holds it (attachedTo), so it moves with the object; the camera is placed
// where its node is at t = 0. Off by default: a model's lights are its author's stage.

#include <optional>
#include <vector>

#include "geometry/GltfModel.h"
#include "scene/Lights.h"
#include "scene/Scene.h"

namespace shadelab::scene::loader {

// What the objects' models brought, gathered while the objects are read. A light or camera is
// first "pending" with the index of its node among its object's parts (GltfParts.h), made
// absolute when the object's index is known (ObjectReader).
struct ModelLights {
    struct Pending {
        Light light;
        int part;
    };
    std::vector<Pending> pending;
    std::vector<Light> lights; // attachedTo set: appended after the scene's own lights
    struct Camera {
        geometry::GltfCamera camera;
        int part = -1;
    };
    std::optional<Camera> pendingCamera, camera; // the first one only

    // The pending ones, whose object is `objectIndex` and whose parts follow it.
    void resolve(int objectIndex);
};

// The light of `light` as shadelab's, in its node's space (attachedTo is set by resolve):
// colour · intensity / pi as Li, inverse-square attenuation, the cone in degrees.
Light sceneLight(const geometry::GltfLight& light);

// Places the scene's camera where the camera node is, looking along its -z, at t = 0.
void placeFileCamera(const ModelLights::Camera& camera, const std::vector<glm::mat4>& world,
                     Scene& scene);

} // namespace shadelab::scene::loader
