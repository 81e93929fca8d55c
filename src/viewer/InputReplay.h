// SPDX-License-Identifier: MIT
#pragma once
// --input FILE: timed key and mouse events, replayed frame by frame (docs/viewer.md).
//
// One event a line, "FRAME WHAT ...", applied just before frame FRAME (0 is the first) is
// drawn. '#' starts a comment; blank lines are skipped. Frames never go backwards.
//
//   12 key W down          a key, by name (W, 1, TAB, ESCAPE, F12, ...), down or up
//   30 mouse down left     a mouse button: left, right or middle (default left)
//   31 mouse move 140 96   the cursor, in window coordinates
//   32 click 140 96 right  move there, press and release: a click (default left)
//   40 scroll -1           the scroll wheel's vertical offset
//   50 resize 320 160      the window's new size in screen coordinates
//
// A mistake throws ReplayError naming FILE:LINE, what is wrong and what was expected.

#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "viewer/InputEvent.h"

namespace shadelab::viewer {

class ReplayError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct TimedEvent {
    int frame = 0;
    InputEvent event;
};

class InputReplay {
public:
    InputReplay() = default;
    // `label` names the text in errors (the file's path).
    static InputReplay parse(std::string_view text, const std::string& label);
    static InputReplay load(const std::filesystem::path& file);

    // The events due at or before `frame` that have not been taken yet, in file order.
    std::vector<InputEvent> take(int frame);

    const std::vector<TimedEvent>& events() const { return events_; }
    // The last frame any event names, or -1 for an empty replay.
    int lastFrame() const { return events_.empty() ? -1 : events_.back().frame; }

private:
    std::vector<TimedEvent> events_;
    std::size_t next_ = 0;
};

} // namespace shadelab::viewer
