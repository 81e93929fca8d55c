// SPDX-License-Identifier: MIT
#pragma once
// `bench --scene S --json`: the run's results as one JSON document, for the table of
// docs/performance.md ("Performance kept") that each landing adds a row to.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "render/FrameStats.h"
#include "scene/Scene.h"

namespace shadelab::app {

struct BenchPathResult {
    std::string name;
    render::FrameStats stats;               // one steady frame
    std::optional<std::uint64_t> fragments; // fragment shader invocations, where counted
    double medianMs = 0, p10Ms = 0, p90Ms = 0, variation = 0;
    double cpuMedianMs = 0; // the process's CPU time, the rasteriser's threads included
};

struct BenchRun {
    std::string scene;
    scene::ImageSize size;
    std::string renderer; // GL_RENDERER
    int repetitions = 0;
    std::vector<BenchPathResult> paths;
};

// The document, with the machine's load average (/proc/loadavg) at the end of the run, since
// a shared machine's milliseconds mean little without it.
std::string benchJson(const BenchRun& run);

} // namespace shadelab::app
