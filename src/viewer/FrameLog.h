// SPDX-License-Identifier: MIT
#pragma once
// `view --frame-log FILE`: one line per drawn frame, its time from its start to the next
// frame's and how it was drawn (moving or at rest, the budget's step, the samples), so that a
// replayed drag can be measured (docs/performance.md, "Moving frames within a budget"). The
// file is written once, when the viewer closes, whole or not at all.

#include <filesystem>
#include <string>
#include <vector>

namespace shadelab::viewer {

struct LoggedFrame {
    int frame = 0;
    double milliseconds = 0.0;
    bool moving = false;
    int step = 0;    // viewer/RestingDetail.h's ladder: 0 full, 1 one shadow tap, 2 half size
    int samples = 1; // MSAA samples of the frame
};

class FrameLog {
public:
    void add(const LoggedFrame& frame) { frames_.push_back(frame); }
    const std::vector<LoggedFrame>& frames() const { return frames_; }
    // "frame milliseconds moving step samples", a header line first; then a summary line per
    // kind of frame as a comment: count and median milliseconds (and frames a second).
    std::string text() const;
    // Writes text() to `file` through a temporary beside it, so a failed write leaves no
    // partial log.
    void write(const std::filesystem::path& file) const;

private:
    std::vector<LoggedFrame> frames_;
};

} // namespace shadelab::viewer
