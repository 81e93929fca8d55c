// SPDX-License-Identifier: MIT
#pragma once
// Drawing an animation's frames into its FrameFolder, one GL context and one Renderer for all
// of them, so frame i is the picture `render --time` gives for frame i's time.

#include "app/FrameFolder.h"
#include "app/Progress.h"
#include "cli/AnimationPlan.h"
#include "cli/SceneOptions.h"

namespace shadelab::app {

struct FrameCount {
    int rendered = 0;
    int reused = 0; // complete from an earlier run, not drawn again
};

// Throws scene::SceneError, before any GL work, when a frame's camera (orbited) or an object's
// matrices at a frame's time are not finite, naming the frame's time.
void requireFiniteFrames(cli::SceneRequest& request, const cli::AnimationPlan& plan);

// Draws every frame the folder lacks, in order, and writes each one as it is done; `count`
// follows along. Throws Interrupted (Interrupt.h) between frames after a Ctrl+C. The GL context
// is made only when a frame is missing, and the folder only when a frame is written.
void renderFrames(cli::SceneRequest& request, const cli::AnimationPlan& plan, int samples,
                  const FrameFolder& folder, Progress& progress, FrameCount& count);

// How many of frames 0 to frames - 1 the folder holds.
int completeFrames(const FrameFolder& folder, int frames);

} // namespace shadelab::app
