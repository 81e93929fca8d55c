// SPDX-License-Identifier: MIT
// `shadelab pick` as SCENE_FORMAT.md's Picking says: one JSON line per --at, null for the
// background, and one error line with a non-zero exit and nothing on stdout for bad input.

#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "RunShadelab.h"

namespace shadelab::testing {
namespace {

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::size_t start = 0;
    while (start < text.size()) {
        const std::size_t end = text.find('\n', start);
        out.push_back(text.substr(start, end - start));
        start = end == std::string::npos ? text.size() : end + 1;
    }
    return out;
}

// Four-spheres from above: at east's top, (2, 1, 0), 7 units below the eye, 1 unit is
// 720 / (2 * 7 * tan 30) = 89.1 pixels, so the top is seen at pixel (818, 360); the corner
// sees the background.
TEST(PickCli, EachPixelGetsOneJsonLineInOrder) {
    Sandbox sandbox;
    const RunResult r = sandbox.run({"pick", "--at", "818,360", "--at", "0,0", "--at=461,360"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const std::vector<std::string> out = lines(r.out);
    ASSERT_EQ(out.size(), 3u) << r.out;
    EXPECT_EQ(
        out[0].rfind(R"({"pixel": [818, 360], "object": "east", "index": 0, "position": [)", 0), 0u)
        << out[0];
    EXPECT_EQ(out[1], R"({"pixel": [0, 0], "object": null, "index": null})");
    EXPECT_NE(out[2].find(R"("object": "west", "index": 1)"), std::string::npos) << out[2];
    // The point is east's top, within a pixel's width (1/78 of a unit) of (2, 1, 0).
    float x = 0, y = 0, z = 0;
    ASSERT_EQ(
        std::sscanf(out[0].c_str() + out[0].find("\"position\": [") + 13, "%f, %f, %f", &x, &y, &z),
        3);
    EXPECT_NEAR(x, 2.0f, 0.013f);
    EXPECT_NEAR(y, 1.0f, 0.01f);
    EXPECT_NEAR(z, 0.0f, 0.013f);
}

TEST(PickCli, AnObjectWithoutANameIsNull) {
    Sandbox sandbox;
    sandbox.write("s.json", R"({"camera": {"eye": [0, 0, 5], "target": [0, 0, 0]},
      "objects": [{"mesh": "sphere", "material": {}}]})");
    const RunResult r = sandbox.run({"pick", "s.json", "--size", "64x48", "--at", "32,24"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.out.rfind(R"({"pixel": [32, 24], "object": null, "index": 0, "position": [)", 0),
              0u)
        << r.out;
}

struct BadPick {
    std::vector<std::string> args;
    std::string expected;
};

TEST(PickCli, BadInputIsOneLineAndNoOutput) {
    const std::vector<BadPick> cases{
        {{"pick", "--at", "1280,5"}, "outside the 1280x720 picture"},
        {{"pick", "--size", "64x48", "--at", "3,48"}, "and Y 0 to 47"},
        {{"pick", "--at", "-1,5"}, "outside"},
        {{"pick", "--at", "3;4"}, "not a pixel X,Y"},
        {{"pick", "--at", "3,"}, "not a pixel X,Y"},
        {{"pick", "--at", "1.5,2"}, "not a pixel X,Y"},
        {{"pick", "--at", "10,10", "--at", "x"}, "not a pixel X,Y"},
        {{"pick"}, "give at least one pixel"},
        {{"pick", "nosuchscene", "--at", "1,1"}, "the built-in scenes are: "},
        {{"pick", "four-sphere", "--at", "1,1"}, "did you mean 'four-spheres'?"},
    };
    Sandbox sandbox;
    for (const BadPick& c : cases) {
        const RunResult r = sandbox.run(c.args);
        EXPECT_NE(r.exitCode, 0) << c.expected;
        EXPECT_TRUE(r.out.empty()) << "partial output: " << r.out;
        EXPECT_NE(r.err.find(c.expected), std::string::npos) << r.err;
        EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
    }
}

} // namespace
} // namespace shadelab::testing
