// SPDX-License-Identifier: MIT
#pragma once
// The benchmark's yardstick: the four-spheres frame drawn with bare GL calls and nothing of
// the engine in between: the same triangles, the same GLSL, the same uniforms.

#include <memory>

#include "scene/Scene.h"

namespace shadelab::app {

class RawGlFrame {
public:
    // Snapshots the scene's geometry, materials, camera and lights at `width` x `height`.
    RawGlFrame(const scene::Scene& scene, int width, int height);
    ~RawGlFrame();
    RawGlFrame(const RawGlFrame&) = delete;
    RawGlFrame& operator=(const RawGlFrame&) = delete;

    // Clears, draws every object and waits for the GPU (glFinish).
    void draw();

private:
    struct State;
    std::unique_ptr<State> state_;
};

} // namespace shadelab::app
