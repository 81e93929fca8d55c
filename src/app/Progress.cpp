// SPDX-License-Identifier: MIT
#include "app/Progress.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace shadelab::app {

Progress::Progress(std::string label, int total, bool enabled)
    : label_(std::move(label)), total_(std::max(total, 1)),
      enabled_(enabled && ::isatty(STDERR_FILENO) == 1), start_(std::chrono::steady_clock::now()) {}

Progress::~Progress() {
    if (drawn_) {
        std::fputs("\n", stderr);
    }
}

void Progress::draw(const std::string& tail) {
    constexpr int width = 28;
    const int filled = done_ * width / total_;
    // \r and the erase-line sequence redraw the one line in place.
    std::fprintf(stderr, "\r\033[K%s %*d/%d [%s%s] %3d%%%s", label_.c_str(),
                 static_cast<int>(std::to_string(total_).size()), done_, total_,
                 std::string(static_cast<std::size_t>(filled), '#').c_str(),
                 std::string(static_cast<std::size_t>(width - filled), '.').c_str(),
                 done_ * 100 / total_, tail.c_str());
    std::fflush(stderr);
    drawn_ = true;
}

void Progress::update(int done, int skipped) {
    if (!enabled_) {
        return;
    }
    done_ = done;
    const int worked = done - skipped;
    std::string tail;
    if (worked > 0) {
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
        const double perStep = seconds / worked;
        char text[96];
        std::snprintf(text, sizeof text, "  %.2f s a frame, %.0f s left", perStep,
                      perStep * (total_ - done));
        tail = text;
    }
    draw(tail);
}

void Progress::note(const std::string& text) {
    if (enabled_) {
        draw("  " + text);
    }
}

} // namespace shadelab::app
