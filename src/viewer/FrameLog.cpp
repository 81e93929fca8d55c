// SPDX-License-Identifier: MIT
#include "viewer/FrameLog.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace shadelab::viewer {
namespace {

std::string format(const char* pattern, double a, double b, double c) {
    char line[160];
    std::snprintf(line, sizeof line, pattern, a, b, c);
    return line;
}

double median(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    const std::size_t n = values.size();
    return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

} // namespace

std::string FrameLog::text() const {
    std::string out = "# frame milliseconds moving step samples\n";
    std::vector<double> moving, resting;
    for (const LoggedFrame& f : frames_) {
        char line[96];
        std::snprintf(line, sizeof line, "%d %.3f %d %d %d\n", f.frame, f.milliseconds,
                      f.moving ? 1 : 0, f.step, f.samples);
        out += line;
        (f.moving ? moving : resting).push_back(f.milliseconds);
    }
    for (const auto& [label, times] : {std::pair{"moving", &moving}, {"resting", &resting}}) {
        if (times->empty()) {
            continue;
        }
        const double m = median(*times);
        out += std::string("# ") + label +
               format(": %.0f frames, median %.2f ms (%.1f frames a second)\n",
                      static_cast<double>(times->size()), m, 1000.0 / m);
    }
    return out;
}

void FrameLog::write(const std::filesystem::path& file) const {
    const std::filesystem::path temporary = file.string() + ".part";
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        out << text();
        if (!out.flush()) {
            std::error_code ignored;
            std::filesystem::remove(temporary, ignored);
            throw std::runtime_error("cannot write the frame log " + file.string() +
                                     "; check that its folder exists and is writable");
        }
    }
    std::filesystem::rename(temporary, file);
}

} // namespace shadelab::viewer
