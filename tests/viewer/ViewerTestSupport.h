// SPDX-License-Identifier: MIT
#pragma once
// What the viewer's GL and CLI tests share: a small viewer, sphere measurements, and running
// the real shadelab binary.

#include <cmath>
#include <filesystem>
#include <memory>
#include <string>

#include "io/Image.h"
#include "viewer/Viewer.h"

namespace shadelab::testing {

// Small enough that the whole viewer suite runs in seconds on llvmpipe.
inline constexpr scene::ImageSize smallSize{256, 192};

std::unique_ptr<viewer::Viewer> openViewer(const std::string& sceneName,
                                           viewer::ViewerOptions options = {});
// Draws `count` frames one after another.
void frames(viewer::Viewer& viewer, int count);

// A fresh empty directory under the system's temporary directory.
std::filesystem::path scratchDirectory(const std::string& name);
void writeText(const std::filesystem::path& file, const std::string& text);

// The bounding box of the lit region connected to the first lit pixel found walking from
// (x, y) in steps of (dx, dy); "lit" means some channel above a threshold over the
// background. The box's width and height are in whole pixels; aspect() comes from the
// region's second moments (sqrt(var x / var y)), which resolves far less than a pixel.
struct Blob {
    int width = 0;
    int height = 0;
    double varianceX = 0.0;
    double varianceY = 0.0;
    double aspect() const { return varianceY > 0.0 ? std::sqrt(varianceX / varianceY) : 0.0; }
};
Blob blobFrom(const io::Image& image, int x, int y, int dx, int dy);

// How many pixels differ by more than `tolerance` in some channel.
std::size_t countDifferent(const io::Image& a, const io::Image& b, int tolerance = 2);

struct ProcessResult {
    int exitCode = -1;
    std::string out;
    std::string err;
};
// Runs `shadelab ARGS` through the shell, with `environment` (e.g. "env -u DISPLAY") first.
ProcessResult runShadelab(const std::string& args, const std::string& environment = "");

} // namespace shadelab::testing
