// SPDX-License-Identifier: MIT
#pragma once
// Animated GIFs, written atomically as PNGs are (AtomicFile.h): the target is the old file
// untouched or the complete new one.
//
// A GIF holds at most 256 colours a frame. They are chosen once, from a histogram of every
// frame (io/GifPalette.h), so a colour does not flicker from frame to frame as it would with a
// palette per frame; the file carries them as its one global table. Each frame is then mapped
// onto it with Floyd-Steinberg dithering. giflib writes the file. Frames come from a callback,
// twice each (once for the histogram, once to write), so only one is ever in memory.

#include <filesystem>
#include <functional>

#include "io/Image.h"

namespace shadelab::io {

struct GifAnimation {
    int frameCount = 0;
    double fps = 25.0;      // delays are hundredths of a second, rounded so the total stays exact
    // 0 (none) to 1 (full Floyd-Steinberg). Three quarters of the error passed on keeps a sky
    // free of bands with less grain (docs/animate.md measures it).
    float dithering = 0.75f;
    // Frame i, every one of the same size. May throw; the file is then not written.
    std::function<Image(int)> frame;
};

// Writes an endlessly looping GIF. Throws IoError naming the file and the reason, or whatever
// `frame` threw.
void writeGif(const std::filesystem::path& file, const GifAnimation& animation);

// The delay of frame i in hundredths of a second at `fps`: the differences of the rounded
// times, so that 30 fps plays 3, 3, 4, 3, 3, 4... and n frames last n / fps seconds.
int gifDelayOf(int frame, double fps);

} // namespace shadelab::io
