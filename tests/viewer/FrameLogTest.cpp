// SPDX-License-Identifier: MIT
// `view --frame-log`: one line per frame and the medians of the moving and resting frames.

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "viewer/FrameLog.h"

namespace shadelab::viewer {
namespace {

TEST(FrameLog, ListsEveryFrameAndTheMedianOfEachKind) {
    FrameLog log;
    log.add({.frame = 0, .milliseconds = 200.0, .moving = false, .step = 0, .samples = 4});
    log.add({.frame = 1, .milliseconds = 30.0, .moving = true, .step = 1, .samples = 1});
    log.add({.frame = 2, .milliseconds = 10.0, .moving = true, .step = 2, .samples = 1});
    log.add({.frame = 3, .milliseconds = 50.0, .moving = true, .step = 2, .samples = 1});
    const std::string text = log.text();
    EXPECT_NE(text.find("\n0 200.000 0 0 4\n"), std::string::npos) << text;
    EXPECT_NE(text.find("\n3 50.000 1 2 1\n"), std::string::npos) << text;
    // The middle of 10, 30 and 50 ms: 30 ms, 33.3 frames a second.
    EXPECT_NE(text.find("# moving: 3 frames, median 30.00 ms (33.3 frames a second)"),
              std::string::npos)
        << text;
    EXPECT_NE(text.find("# resting: 1 frames, median 200.00 ms (5.0 frames a second)"),
              std::string::npos)
        << text;
}

TEST(FrameLog, AFolderThatDoesNotExistLeavesNoFile) {
    FrameLog log;
    log.add({.frame = 0, .milliseconds = 1.0});
    const std::filesystem::path file =
        std::filesystem::temp_directory_path() / "shadelab-no-such-folder-9431" / "frames.txt";
    EXPECT_THROW(log.write(file), std::runtime_error);
    EXPECT_FALSE(std::filesystem::exists(file));
}

} // namespace
} // namespace shadelab::viewer
