// SPDX-License-Identifier: MIT
#pragma once
// What one frame's passes share, made once at the start of Renderer::render and handed to
// each of them: the scene and its frame, the rules and display transform of this frame, which
// optional lighting is on, and the counters the passes add to. Nothing of it outlives the
// frame, so no pass can read a value that another frame left.

#include "lighting/Evaluate.h"
#include "render/FrameStats.h"
#include "render/Teaching.h"
#include "scene/Frame.h"
#include "scene/Scene.h"

namespace shadelab::render {

struct FrameContext {
    const scene::Scene& scene;
    const scene::Frame& frame;
    DrawRules rules;                    // from the options and the teaching mistakes
    lighting::DisplayTransform display; // exposure and tone curve
    bool srgb = true;                   // the scene's output encoding
    bool shadows = false;               // a light casts them and the options allow them
    ShadowLayout shadowLayout;          // what the SHADOWS variant is compiled for, if shadows
    bool environment = false;           // the scene's environment light is on
    float environmentIntensity = 1.0f;
    FrameStats& stats;
};

} // namespace shadelab::render
