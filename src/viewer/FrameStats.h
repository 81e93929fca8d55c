// SPDX-License-Identifier: MIT
#pragma once
// Frame times for the panel: the last few, for a small graph, and a smoothed FPS.

#include <array>
#include <cstddef>

namespace shadelab::viewer {

class FrameStats {
public:
    static constexpr std::size_t historySize = 120; // two seconds at 60 FPS

    void add(double frameSeconds);

    // Milliseconds, oldest first from offset(); for ImGui::PlotLines.
    const float* history() const { return history_.data(); }
    int offset() const { return static_cast<int>(next_); }
    int count() const { return static_cast<int>(historySize); }

    double averageMilliseconds() const; // over the frames recorded, up to historySize
    double framesPerSecond() const;

private:
    std::array<float, historySize> history_{};
    std::size_t next_ = 0;
    std::size_t recorded_ = 0;
};

} // namespace shadelab::viewer
