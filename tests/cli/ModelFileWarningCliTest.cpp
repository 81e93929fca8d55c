// SPDX-License-Identifier: MIT
// The environment light leaves a model file's model out (docs/model-files.md): a scene with
// both still renders, with one warning line naming the file, from the scene or from --model.

#include <algorithm>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>

#include "RunShadelab.h"

namespace shadelab::testing {
namespace {

int lineCount(const std::string& text) {
    return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

std::string phongFile() {
    std::ifstream in(std::string(SHADELAB_GRADE_DATA) + "/phong-right.brdf");
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string skyScene(const std::string& environment, const std::string& model) {
    return R"({"camera": {"eye": [0, 0, 5], "target": [0, 0, 0]},
               "lights": [{"type": "point", "position": [0, 5, 5]}],
               "sky": {"gradient": {"zenith": [0.1, 0.3, 0.8], "horizon": [0.8, 0.85, 0.9],
                                    "nadir": [0.2, 0.2, 0.2]}}, )" +
           environment + R"("objects": [{"mesh": "sphere", "material": {"model": ")" + model +
           R"("}}, {"mesh": "cube", "material": {"model": ")" + model + R"("}}]})";
}

TEST(ModelFileWarningCli, AnEnvironmentLightBesideAFileModelIsOneWarning) {
    Sandbox sandbox;
    sandbox.write("mine.brdf", phongFile());
    const std::string lit = R"("environmentLight": {"intensity": 1}, )";
    sandbox.write("sky.json", skyScene(lit, "mine.brdf"));
    sandbox.write("builtin.json", skyScene(lit, "phong"));
    sandbox.write("unlit.json", skyScene("", "mine.brdf"));

    // Two objects share the file: still one line.
    const RunResult sky = sandbox.run({"render", "sky.json", "--size", "32x24", "-o", "s.png"});
    EXPECT_EQ(sky.exitCode, 0) << sky.err;
    EXPECT_EQ(lineCount(sky.err), 1) << sky.err;
    EXPECT_NE(sky.err.find("warning: sky.json: the environment light leaves the model of "
                           "mine.brdf out"),
              std::string::npos)
        << sky.err;
    // A built-in model has the sky's rule; a file without an environment light loses nothing.
    EXPECT_EQ(sandbox.run({"render", "builtin.json", "--size", "32x24", "-o", "b.png"}).err, "");
    EXPECT_EQ(sandbox.run({"render", "unlit.json", "--size", "32x24", "-o", "u.png"}).err, "");
    // --model puts the file on every object after loading: the warning speaks of it too.
    const RunResult overridden = sandbox.run(
        {"render", "builtin.json", "--model", "mine.brdf", "--size", "32x24", "-o", "o.png"});
    EXPECT_EQ(overridden.exitCode, 0) << overridden.err;
    EXPECT_EQ(lineCount(overridden.err), 1) << overridden.err;
    EXPECT_NE(overridden.err.find("leaves the model of mine.brdf out"), std::string::npos)
        << overridden.err;
}

} // namespace
} // namespace shadelab::testing
