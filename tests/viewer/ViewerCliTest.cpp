// SPDX-License-Identifier: MIT
// `shadelab view` as a user runs it: --frames/--screenshot/--input, and no display at all.

#include <algorithm>

#include <gtest/gtest.h>

#include "ViewerTestSupport.h"
#include "io/PngFile.h"

namespace shadelab {
namespace {

TEST(ViewerCli, WithoutADisplayItSaysOneLineAndFails) {
    const testing::ProcessResult result =
        testing::runShadelab("view four-spheres --frames 1", "env -u DISPLAY -u WAYLAND_DISPLAY");
    std::printf("[ measured ] exit %d, stderr: %s", result.exitCode, result.err.c_str());
    EXPECT_NE(result.exitCode, 0);
    EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
    EXPECT_NE(result.err.find("shadelab render"), std::string::npos) << result.err;
    EXPECT_EQ(result.err.find("Segmentation"), std::string::npos);
}

TEST(ViewerCli, FramesAndScreenshotWriteThePicture) {
    const std::filesystem::path dir = testing::scratchDirectory("cli");
    testing::writeText(dir / "input.txt", "0 key 4 down\n1 resize 200 100\n");
    const testing::ProcessResult result = testing::runShadelab(
        "view four-spheres --size 256x192 --frames 4 --input '" + (dir / "input.txt").string() +
        "' --screenshot '" + (dir / "shot.png").string() + "'");
    ASSERT_EQ(result.exitCode, 0) << result.err;
    const io::Image shot = io::readPng(dir / "shot.png");
    EXPECT_EQ(shot.width(), 200);
    EXPECT_EQ(shot.height(), 100);
    EXPECT_NE(result.out.find("4 frames"), std::string::npos) << result.out;
}

TEST(ViewerCli, ABadInputFileNamesFileAndLine) {
    const std::filesystem::path dir = testing::scratchDirectory("cli-bad");
    testing::writeText(dir / "bad.txt", "0 key W down\n3 key W sideways\n");
    const testing::ProcessResult result =
        testing::runShadelab("view --frames 2 --input '" + (dir / "bad.txt").string() + "'");
    EXPECT_NE(result.exitCode, 0);
    EXPECT_NE(result.err.find("bad.txt:2: 'sideways' should be 'down' or 'up'"), std::string::npos)
        << result.err;
}

TEST(ViewerCli, BadArgumentsAreUsageErrors) {
    EXPECT_EQ(testing::runShadelab("view --frames 0").exitCode, 2);
    EXPECT_EQ(testing::runShadelab("view --model nope").exitCode, 2);
    // Refused before a window opens, naming view's own option, as render -o refuses them.
    for (const char* name : {"x.jpg", "shot"}) {
        const testing::ProcessResult bad =
            testing::runShadelab(std::string("view --frames 2 --screenshot ") + name);
        EXPECT_EQ(bad.exitCode, 2) << name;
        EXPECT_NE(bad.err.find("--screenshot '" + std::string(name) + "' must end in .png"),
                  std::string::npos)
            << bad.err;
        EXPECT_EQ(bad.err.find("-o"), std::string::npos) << bad.err;
    }
    EXPECT_EQ(testing::runShadelab("view --samples 99").exitCode, 2);
    const testing::ProcessResult help = testing::runShadelab("view --help");
    EXPECT_EQ(help.exitCode, 0);
    EXPECT_NE(help.out.find("--screenshot"), std::string::npos);
}

} // namespace
} // namespace shadelab
