// SPDX-License-Identifier: MIT
#pragma once
// The camera and the lights in two uniform buffers that every program reads (std140, bindings
// of render/UniformBlocks.h). It observes the camera and the light set: a notification only
// marks the buffer stale, and bind() uploads what is stale, from the frame (scene/Frame.h).
// So one camera move is one upload per frame in total, however many programs draw, and a
// frame with no change uploads nothing.
//
// Two changes come from the frame, not from a subject: the target's aspect ratio (a resized
// window) and the lights that objects carry (they move with time). bind() compares those with
// what it last uploaded.

#include <cstddef>
#include <vector>

#include "gl/Buffer.h"
#include "render/UniformBlocks.h"
#include "scene/Camera.h"
#include "scene/Frame.h"
#include "scene/Lights.h"

namespace shadelab::render {

class SharedUniforms {
public:
    SharedUniforms(); // needs a current GL context

    // Starts observing these subjects; a no-op when already observing exactly them.
    void observe(const scene::Camera& camera, const scene::LightSet& lights);
    // Uploads what is stale, as this frame has it, and binds both buffers to their bindings.
    void bind(const scene::Frame& frame);

    // Ties a linked program's Camera and Lights blocks to the bindings; a program without one
    // of them (it may be optimised out) is left alone. Throws when the driver's size of a
    // block differs from the C++ mirror's, which would mean the two layouts disagree.
    static void connect(GLuint program);

    // How many times camera / light data went to the GPU (for tests of the Observer).
    std::size_t cameraUploads() const { return cameraUploads_; }
    std::size_t lightUploads() const { return lightUploads_; }

private:
    gl::Buffer camera_;
    gl::Buffer lights_;
    scene::Subscription cameraSubscription_;
    scene::Subscription lightsSubscription_;
    const scene::Camera* observedCamera_ = nullptr;
    const scene::LightSet* observedLights_ = nullptr;
    bool cameraStale_ = true;
    bool lightsStale_ = true;
    float uploadedAspect_ = 0.0f;
    std::vector<scene::Light> uploadedLights_; // kept only while some light is attached
    std::size_t cameraUploads_ = 0;
    std::size_t lightUploads_ = 0;
};

} // namespace shadelab::render
