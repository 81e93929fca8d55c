// SPDX-License-Identifier: MIT
#include "scene/Frame.h"

#include "scene/Scene.h"

namespace shadelab::scene {

Frame frameOf(const Scene& scene, float aspectRatio, double timeSeconds) {
    Frame frame;
    frame.timeSeconds = timeSeconds;
    frame.aspectRatio = aspectRatio;
    frame.camera = scene.camera.stateAt(aspectRatio);
    frame.world = scene.worldMatrices(timeSeconds);
    frame.lights = scene.lights.state();
    for (Light& light : frame.lights.lights) {
        if (light.attachedTo < 0 ||
            static_cast<std::size_t>(light.attachedTo) >= frame.world.size()) {
            continue;
        }
        light = placedOnObject(light, frame.world[static_cast<std::size_t>(light.attachedTo)]);
        frame.hasAttachedLights = true;
    }
    return frame;
}

} // namespace shadelab::scene
