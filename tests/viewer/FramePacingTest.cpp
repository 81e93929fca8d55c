// SPDX-License-Identifier: MIT
// The interactive viewer's pacing (viewer/FramePacing.h), with a pretend wait and event count:
// at rest it sleeps until an event, an animated scene waits one frame period and no event,
// and after an event a few frames more are drawn for the panel.

#include <chrono>
#include <cstddef>

#include <gtest/gtest.h>

#include "viewer/FramePacing.h"

namespace shadelab::viewer {
namespace {

struct PretendWindow {
    std::size_t events = 0;
    int unlimitedWaits = 0; // waits with no time limit: sleeping until an event
    int eventAfterWaits = -1;
    double waitedSeconds = 0.0;

    void wait(double timeout) {
        if (timeout < 0.0) {
            ++unlimitedWaits;
            if (unlimitedWaits == eventAfterWaits) {
                ++events;
            }
        } else {
            waitedSeconds += timeout;
            const auto until = std::chrono::steady_clock::now() +
                               std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                   std::chrono::duration<double>(timeout));
            while (std::chrono::steady_clock::now() < until) {
            }
        }
    }
};

void waitOnce(FramePacing& pacing, PretendWindow& window, const NextFrame& next) {
    pacing.frameBegins();
    pacing.waitForNext(
        next, [&](double t) { window.wait(t); }, [&] { return window.events; },
        [] { return false; });
}

TEST(FramePacing, ARestingWindowSleepsUntilAnEventThenSettles) {
    FramePacing pacing(0.001);
    PretendWindow window;
    window.events = 1; // the window's first events
    // The first frames after those events settle the panel, without sleeping.
    for (int i = 0; i < FramePacing::settleFrames; ++i) {
        waitOnce(pacing, window, {});
        EXPECT_FALSE(pacing.sleptForEvent()) << i;
    }
    EXPECT_EQ(window.unlimitedWaits, 0);
    // Then nothing moves: the third wait sleeps until the event that comes on its 3rd wake.
    window.eventAfterWaits = 3;
    waitOnce(pacing, window, {});
    EXPECT_TRUE(pacing.sleptForEvent());
    EXPECT_EQ(window.unlimitedWaits, 3);
    EXPECT_EQ(window.events, 2u);
    // The event is drawn, and the panel settles for settleFrames more before the next sleep.
    for (int i = 0; i < FramePacing::settleFrames; ++i) {
        waitOnce(pacing, window, {});
        EXPECT_FALSE(pacing.sleptForEvent()) << i;
    }
    EXPECT_EQ(window.unlimitedWaits, 3);
    window.eventAfterWaits = 4;
    waitOnce(pacing, window, {});
    EXPECT_EQ(window.unlimitedWaits, 4);
}

TEST(FramePacing, AnAnimatedSceneWaitsAFramePeriodAndNoEvent) {
    FramePacing pacing(0.02);
    PretendWindow window;
    for (int i = 0; i < 5; ++i) {
        const auto start = std::chrono::steady_clock::now();
        waitOnce(pacing, window, {.animated = true});
        const double took =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        EXPECT_GE(took, 0.02) << "no faster than the frame rate";
        EXPECT_FALSE(pacing.sleptForEvent());
    }
    EXPECT_EQ(window.unlimitedWaits, 0);
    EXPECT_GT(window.waitedSeconds, 0.0);
}

TEST(FramePacing, BusyFramesNeverSleepForAnEvent) {
    FramePacing pacing(0.001);
    PretendWindow window;
    for (int i = 0; i < 2 * FramePacing::settleFrames + 2; ++i) {
        waitOnce(pacing, window, {.busy = true}); // a held key, a motion just stopped
    }
    EXPECT_EQ(window.unlimitedWaits, 0);
}

// A scene with model files looks at them at rest (docs/viewer.md, "Model files"): the wait
// ends after pollSeconds with no event and says so, and never sleeps without a limit.
TEST(FramePacing, AtRestAPollWakesWithoutAnEvent) {
    FramePacing pacing(0.001);
    PretendWindow window;
    for (int i = 0; i < FramePacing::settleFrames; ++i) {
        waitOnce(pacing, window, {.pollSeconds = 0.02});
    }
    const auto start = std::chrono::steady_clock::now();
    waitOnce(pacing, window, {.pollSeconds = 0.02});
    const double waited =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_TRUE(pacing.wokeToPoll());
    EXPECT_EQ(window.unlimitedWaits, 0);
    EXPECT_GE(waited, 0.02);
    EXPECT_LT(waited, 0.5);
    // Without a poll the same wait sleeps until an event, and no poll woke it.
    window.eventAfterWaits = 1;
    waitOnce(pacing, window, {});
    EXPECT_FALSE(pacing.wokeToPoll());
    EXPECT_EQ(window.unlimitedWaits, 1);
}

} // namespace
} // namespace shadelab::viewer
