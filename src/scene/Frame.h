// SPDX-License-Identifier: MIT
#pragma once
// One frame's derived state: what a scene looks like at time t through a target of a given
// aspect ratio. It is computed once per frame from a scene that it does not change, and the
// renderer, the shadow maps, the pick pass and the overlay all read the same one, so they can
// never disagree about where an object or a light is.

#include <vector>

#include <glm/mat4x4.hpp>

#include "scene/Camera.h"
#include "scene/Lights.h"

namespace shadelab::scene {

class Scene;

struct Frame {
    double timeSeconds = 0.0;
    float aspectRatio = 1.0f;     // the target's width over height
    CameraState camera;           // the scene's camera at that aspect ratio
    std::vector<glm::mat4> world; // object i's model matrix at time t, parents first
    LightsState lights;           // every light, those attachedTo an object placed on it
    bool hasAttachedLights = false;
};

// The frame of `scene` at time t, for a target of `aspectRatio`.
Frame frameOf(const Scene& scene, float aspectRatio, double timeSeconds);

} // namespace shadelab::scene
