// SPDX-License-Identifier: MIT
// The viewer's frame pacing (see FramePacing.h).

#include "viewer/FramePacing.h"

namespace shadelab::viewer {

void FramePacing::waitForNext(const NextFrame& next, const Wait& wait, const Count& events,
                              const Quit& quit) {
    slept_ = false;
    wokeToPoll_ = false;
    // Events handled in the frame just drawn: a few frames more for the panel to settle.
    if (events() != eventsSeen_) {
        settling_ = settleFrames;
    }
    // No faster than the frame rate, whatever moves; events that arrive meanwhile are handled
    // (queued for the next frame) and do not cut the wait short.
    const Clock::time_point due = lastFrame_ + std::chrono::duration_cast<Clock::duration>(
                                                   std::chrono::duration<double>(period_));
    for (Clock::time_point now = Clock::now(); now < due && !quit(); now = Clock::now()) {
        wait(std::chrono::duration<double>(due - now).count());
    }
    if (next.animated || next.busy || settling_ > 0) {
        settling_ = settling_ > 0 ? settling_ - 1 : 0;
        eventsSeen_ = events();
        return;
    }
    // At rest: nothing to draw until the window says something, or the poll is due.
    const std::size_t before = eventsSeen_;
    const Clock::time_point pollDue =
        Clock::now() + std::chrono::duration_cast<Clock::duration>(
                           std::chrono::duration<double>(next.pollSeconds));
    while (events() == before && !quit()) {
        if (next.pollSeconds > 0.0) {
            const double left = std::chrono::duration<double>(pollDue - Clock::now()).count();
            if (left <= 0.0) {
                wokeToPoll_ = true;
                slept_ = true;
                return; // settling_ and eventsSeen_ stay: no event came
            }
            wait(left);
        } else {
            wait(-1.0);
        }
        slept_ = true;
    }
    eventsSeen_ = events();
    settling_ = settleFrames;
}

} // namespace shadelab::viewer
