// SPDX-License-Identifier: MIT
#include "viewer/FrameStats.h"

#include <algorithm>
#include <numeric>

namespace shadelab::viewer {

void FrameStats::add(double frameSeconds) {
    history_[next_] = static_cast<float>(frameSeconds * 1000.0);
    next_ = (next_ + 1) % historySize;
    recorded_ = std::min(recorded_ + 1, historySize);
}

double FrameStats::averageMilliseconds() const {
    if (recorded_ == 0) {
        return 0.0;
    }
    // Slots never written hold 0, so summing the whole ring is the sum of those recorded.
    const double sum = std::accumulate(history_.begin(), history_.end(), 0.0);
    return sum / static_cast<double>(recorded_);
}

double FrameStats::framesPerSecond() const {
    const double ms = averageMilliseconds();
    return ms > 0.0 ? 1000.0 / ms : 0.0;
}

} // namespace shadelab::viewer
