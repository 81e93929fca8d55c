// SPDX-License-Identifier: MIT
#pragma once
// `shadelab bench --scene NAME|FILE`: any scene's frame, the optimised renderer beside the
// naive one in the same run, with what each frame asks of GL.

#include <optional>
#include <string>

#include "scene/Scene.h"

namespace shadelab::app {

struct SceneBenchRequest {
    std::string scene;                    // a built-in name or a file
    std::optional<scene::ImageSize> size; // the scene's own when empty
    int repetitions = 9;
    double minTime = 0.3;
};

// Prints Google Benchmark's table, the frame statistics of both paths, and last the line
// "NAME WxH: median A ms, naive B ms, naive/optimised R" for scripts.
void benchScene(const SceneBenchRequest& request);

} // namespace shadelab::app
