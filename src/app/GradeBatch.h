// SPDX-License-Identifier: MIT
#pragma once
// A class's worth at once (docs/exercises.md): each file graded by a process of its own, the
// shadelab binary itself, at most `jobs` at a time, killed after `timeoutSeconds`. The batch
// always finishes: a process killed for time is TIMEOUT, one that dies is CRASH.

#include <functional>
#include <string>
#include <vector>

#include "grade/GradeResult.h"

namespace shadelab::app {

struct BatchPlan {
    std::vector<std::string> files;
    // The arguments every grading process gets after FILE: --against, --values, -o.
    std::vector<std::string> sharedArgs;
    double timeoutSeconds = 30.0;
    int jobs = 1;
};

// Calls `report` once per file, in the order of `files`, as soon as it and those before it are
// done; returns every result in that order.
std::vector<grade::FileResult>
runBatch(const BatchPlan& plan, const std::function<void(const grade::FileResult&)>& report);

} // namespace shadelab::app
