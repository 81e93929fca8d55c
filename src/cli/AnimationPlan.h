// SPDX-License-Identifier: MIT
#pragma once
// The timeline of `shadelab animate`: which times become frames, where the camera is at each,
// and what kind of output they go to. It is parsed and checked whole before anything is
// rendered, so a mistake costs no render time and leaves nothing behind.

#include <string>

#include "cli/Arguments.h"
#include "scene/Camera.h"

namespace shadelab::cli {

enum class AnimationOutput { PngFolder, Gif, Mp4 };

// More frames than this is a slip (a --to in milliseconds, an --fps of 3000), not a slide.
inline constexpr int maxAnimationFrames = 10000;
inline constexpr double minAnimationFps = 0.1; // 10 s a frame: a slide show, not a video
inline constexpr double maxAnimationFps = 240.0;
// A GIF counts its delays in hundredths of a second, and browsers stretch a delay under 2/100 s
// to 1/10 s, so a GIF faster than 50 frames a second plays slower than one at 50.
inline constexpr double maxGifFps = 50.0;
inline constexpr double defaultAnimationFps = 25.0; // 4/100 s a frame: exact in a GIF

struct AnimationPlan {
    double from = 0.0;
    double to = 0.0;
    double fps = defaultAnimationFps;
    int frames = 0;                     // at from, from + 1/fps, ...; `to` itself is not one
    double orbitDegreesPerSecond = 0.0; // the camera's turn about its target
    AnimationOutput output = AnimationOutput::Gif;
    std::string outputPath; // a folder without its trailing '/', or the file

    // Frame i's time in seconds: the time `render --time` is given for the same picture.
    double timeOf(int frame) const { return from + frame / fps; }
    // The camera's turn at frame i, in degrees: 0 at --from.
    double orbitDegreesAt(int frame) const { return orbitDegreesPerSecond * (frame / fps); }
};

// The output kind that `output` names: a folder (a trailing '/' or an existing directory),
// ".gif" or ".mp4", any case. Throws UsageError naming the three for anything else.
AnimationOutput animationOutputOf(const std::string& output);

// --from (default 0), --to (required), --fps (default 25) and --orbit (default 0) from
// `parsed`, and the output; each mistake is a UsageError that says what to write instead.
AnimationPlan parseAnimationPlan(const Arguments& parsed, const std::string& output);

// The camera turned by `degrees` about its target, around its up vector (counter-clockwise
// seen from above for a positive angle with the default up, +y); target and up stay.
scene::CameraDesc orbitedCamera(const scene::CameraDesc& camera, double degrees);

} // namespace shadelab::cli
