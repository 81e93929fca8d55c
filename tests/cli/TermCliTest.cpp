// SPDX-License-Identifier: MIT
// --term (docs/lighting.md, "Term views") as a user meets it: a bad value is one line that
// names the option and every allowed value, with no file written; a model file, whose lighting
// is not split, is refused under diffuse and specular and drawn under the others; and each view
// is a picture of its own.

#include <algorithm>
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "RunShadelab.h"
#include "io/PngFile.h"

namespace shadelab::testing {
namespace {

int lineCount(const std::string& text) {
    return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

const std::string phongFile = std::string(SHADELAB_TEST_DATA) + "/model-files/phong.brdf";

TEST(TermCli, ABadTermIsOneLineNamingTheOptionAndItsValues) {
    Sandbox sandbox;
    for (const char* command : {"render", "compare", "animate"}) {
        std::vector<std::string> args = {command, "--term", "bogus", "-o", "x.png"};
        if (std::string(command) == "animate") {
            args = {command, "--term", "bogus", "--to", "1", "-o", "x.gif"};
        }
        const RunResult r = sandbox.run(args);
        EXPECT_NE(r.exitCode, 0) << command;
        EXPECT_EQ(lineCount(r.err), 1) << command << ": " << r.err;
        EXPECT_NE(r.err.find("--term 'bogus'"), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("all, ambient, diffuse, specular, emissive"), std::string::npos)
            << r.err;
    }
    const RunResult near = sandbox.run({"render", "--term", "specualr", "-o", "x.png"});
    EXPECT_NE(near.err.find("did you mean 'specular'"), std::string::npos) << near.err;
    EXPECT_EQ(sandbox.files(), std::vector<std::string>{});
}

TEST(TermCli, AModelFileIsRefusedUnderDiffuseAndSpecularOnly) {
    Sandbox sandbox;
    for (const char* term : {"diffuse", "specular"}) {
        const RunResult r = sandbox.run(
            {"render", "--model", phongFile, "--term", term, "--size", "32x24", "-o", "x.png"});
        EXPECT_NE(r.exitCode, 0) << term;
        EXPECT_EQ(lineCount(r.err), 1) << r.err;
        EXPECT_NE(r.err.find("--term " + std::string(term)), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("phong.brdf"), std::string::npos) << r.err;
        const RunResult grid = sandbox.run(
            {"compare", "--models", "lambert," + phongFile, "--term", term, "-o", "g.png"});
        EXPECT_NE(grid.exitCode, 0) << grid.out;
        EXPECT_EQ(lineCount(grid.err), 1) << grid.err;
    }
    EXPECT_EQ(sandbox.files(), std::vector<std::string>{});
    for (const char* term : {"all", "ambient", "emissive"}) {
        const RunResult r = sandbox.run(
            {"render", "--model", phongFile, "--term", term, "--size", "32x24", "-o", "x.png"});
        EXPECT_EQ(r.exitCode, 0) << term << ": " << r.err;
    }
}

TEST(TermCli, EachViewIsItsOwnPicture) {
    Sandbox sandbox;
    std::vector<std::vector<std::uint8_t>> pictures;
    for (const char* term : {"all", "ambient", "diffuse", "specular"}) {
        const std::string out = std::string(term) + ".png";
        const RunResult r = sandbox.run({"render", "--term", term, "--size", "64x36", "-o", out});
        ASSERT_EQ(r.exitCode, 0) << r.err;
        pictures.push_back(io::readPng(sandbox.dir() / out).bytes());
    }
    for (std::size_t i = 0; i < pictures.size(); ++i) {
        for (std::size_t j = i + 1; j < pictures.size(); ++j) {
            EXPECT_NE(pictures[i], pictures[j]) << i << " and " << j;
        }
    }
}

} // namespace
} // namespace shadelab::testing
