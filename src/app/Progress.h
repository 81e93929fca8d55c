// SPDX-License-Identifier: MIT
#pragma once
// A progress bar for long commands, on stderr, only where stderr is a terminal: a log or a
// pipe gets nothing from it (the command's summary line says what was done), and --quiet
// turns it off everywhere.
//
//   frames  12/48 [#######.....................]  25%  0.31 s a frame, 11 s left

#include <chrono>
#include <string>

namespace shadelab::app {

class Progress {
public:
    // `total` steps; drawn only if `enabled` and stderr is a terminal.
    Progress(std::string label, int total, bool enabled);
    ~Progress(); // ends the bar's line, so what follows starts on a line of its own

    // `done` steps are complete, of which `skipped` were done before (they cost no time and do
    // not count in the time a step takes).
    void update(int done, int skipped);
    // A short note after the bar, e.g. "encoding the GIF".
    void note(const std::string& text);

private:
    void draw(const std::string& tail);

    std::string label_;
    int total_;
    bool drawn_ = false;
    bool enabled_;
    int done_ = 0;
    std::chrono::steady_clock::time_point start_;
};

} // namespace shadelab::app
