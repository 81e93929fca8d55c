// SPDX-License-Identifier: MIT
#pragma once
// When the interactive viewer draws its next frame (docs/viewer.md, "When it draws"): never
// sooner than one frame period after the last one began, and, when nothing moves, not
// before a window event arrives. So an untouched window sleeps in the event wait and costs no
// CPU, an animated scene is drawn at its frame rate and no faster, and a drag is drawn as
// fast as the frames allow, up to that rate. --frames runs and the tests draw every frame
// without it.
//
// No GLFW here: the wait and the event count come in as functions, so the rules are tested
// without a window.

#include <chrono>
#include <cstddef>
#include <functional>

namespace shadelab::viewer {

// What the frame just drawn says about the next one.
struct NextFrame {
    bool animated = false; // the scene moves by itself (a spin, a path)
    bool busy = false;     // something else changes without an event: a held key, a motion
                           // that has just stopped (the resting frame is still to come)
    // At rest, wake after this many seconds even without an event, to look at something
    // outside the window (a model file being edited); 0: only an event wakes it.
    double pollSeconds = 0.0;
};

class FramePacing {
public:
    using Clock = std::chrono::steady_clock;
    // Sleeps until an event or for at most the given seconds (below 0: no limit).
    using Wait = std::function<void(double timeoutSeconds)>;
    using Count = std::function<std::size_t()>;
    using Quit = std::function<bool()>;

    explicit FramePacing(double framePeriodSeconds = 1.0 / 60.0) : period_(framePeriodSeconds) {}

    // Called as a frame begins.
    void frameBegins() { lastFrame_ = Clock::now(); }
    // Returns when the next frame is due: `events` counts the window events received, which
    // the waits handle; `quit` ends any wait.
    void waitForNext(const NextFrame& next, const Wait& wait, const Count& events,
                     const Quit& quit);
    // Whether the last wait slept for an event, so that the interval between the two frames
    // around it was no frame time (the panel's FPS leaves it out).
    bool sleptForEvent() const { return slept_; }
    // Whether the last wait ended at NextFrame::pollSeconds with no event: the caller looks,
    // and waits again if nothing changed, so no frame is drawn for a look.
    bool wokeToPoll() const { return wokeToPoll_; }
    // Frames to draw after an event, however still the scene: ImGui shows hover and release a
    // frame after the input that caused them.
    static constexpr int settleFrames = 2;

private:
    double period_;
    Clock::time_point lastFrame_ = Clock::now();
    int settling_ = 0;
    std::size_t eventsSeen_ = 0;
    bool slept_ = false;
    bool wokeToPoll_ = false;
};

} // namespace shadelab::viewer
