// SPDX-License-Identifier: MIT
#pragma once
// Reads an animated GIF back with giflib's decoder, as a viewer shows it: each frame composed
// onto the one before, its colours from its local table or else the global one.

#include <filesystem>
#include <vector>

#include "io/Image.h"

namespace shadelab::testing {

struct GifFrame {
    io::Image image;
    int delayHundredths = 0;
};

struct GifFile {
    std::vector<GifFrame> frames;
    bool loops = false; // a NETSCAPE2.0 extension with a loop count of 0 (forever)
};

// Throws std::runtime_error with giflib's reason when the file does not decode.
GifFile readGif(const std::filesystem::path& file);

} // namespace shadelab::testing
