// SPDX-License-Identifier: MIT
// `shadelab render` and friends on good input.

#include <algorithm>
#include <cstdlib>
#include <utility>

#include <gtest/gtest.h>

#include "RunShadelab.h"
#include "io/PngFile.h"

namespace shadelab::testing {
namespace {

TEST(RenderCli, DefaultSceneWritesFourSpheresPngOfTheRequestedSize) {
    Sandbox sandbox;
    const RunResult r = sandbox.run({"render", "--size", "96x64"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("four-spheres.png"), std::string::npos) << r.out;
    const io::Image image = io::readPng(sandbox.dir() / "four-spheres.png");
    EXPECT_EQ(image.width(), 96);
    EXPECT_EQ(image.height(), 64);
    EXPECT_EQ(sandbox.files(), (std::vector<std::string>{"four-spheres.png"}));
}

TEST(RenderCli, EveryModelAndShadingRendersFromTheCommandLine) {
    Sandbox sandbox;
    for (const char* model : {"constant", "lambert", "phong", "blinn", "cook-torrance", "strauss",
                              "ward", "ashikhmin-shirley"}) {
        for (const char* shading : {"flat", "gouraud", "phong"}) {
            const RunResult r = sandbox.run({"render", "--size", "32x24", "--model", model,
                                             "--shading", shading, "-o", "x.png"});
            EXPECT_EQ(r.exitCode, 0) << model << "/" << shading << ": " << r.err;
        }
    }
}

TEST(RenderCli, TheGl33FallbackRendersTheSamePicture) {
    // SHADELAB_GL_VERSION=3.3 makes the context fall back to 3.3 core, as on an older driver.
    Sandbox sandbox;
    const RunResult modern = sandbox.run({"render", "--size", "64x48", "-o", "modern.png"});
    ASSERT_EQ(modern.exitCode, 0) << modern.err;
    EXPECT_NE(modern.out.find("GL 4.5 core"), std::string::npos) << modern.out;
    ::setenv("SHADELAB_GL_VERSION", "3.3", 1);
    const RunResult fallback = sandbox.run({"render", "--size", "64x48", "-o", "fallback.png"});
    ::unsetenv("SHADELAB_GL_VERSION");
    ASSERT_EQ(fallback.exitCode, 0) << fallback.err;
    EXPECT_NE(fallback.out.find("GL 3.3 core"), std::string::npos) << fallback.out;
    EXPECT_EQ(io::readPng(sandbox.dir() / "modern.png").bytes(),
              io::readPng(sandbox.dir() / "fallback.png").bytes());
}

TEST(RenderCli, PresetChangesOnlyTheModelsThatNeedOne) {
    Sandbox sandbox;
    const auto render = [&](const std::vector<std::string>& extra, const std::string& out) {
        std::vector<std::string> args{"render", "compare-sphere", "--size", "64x48", "-o", out};
        args.insert(args.end(), extra.begin(), extra.end());
        const RunResult r = sandbox.run(args);
        EXPECT_EQ(r.exitCode, 0) << r.err;
        return io::readPng(sandbox.dir() / out).bytes();
    };
    // Phong's preset is its defaults; Strauss's is not, and includes the scene's ambient.
    EXPECT_EQ(render({"--model", "phong"}, "a.png"),
              render({"--model", "phong", "--preset"}, "b.png"));
    EXPECT_NE(render({"--model", "strauss"}, "c.png"),
              render({"--model", "strauss", "--preset"}, "d.png"));
}

TEST(RenderCli, SamplesAreOneByDefaultAndFourBlendTheEdges) {
    Sandbox sandbox;
    for (const auto& [out, samples] :
         {std::pair{"default.png", ""}, {"one.png", "1"}, {"four.png", "4"}}) {
        std::vector<std::string> args{"render",  "compare-sphere", "--size", "64x48",
                                      "--model", "constant",       "-o",     out};
        if (*samples) {
            args.insert(args.end(), {"--samples", samples});
        }
        const RunResult r = sandbox.run(args);
        ASSERT_EQ(r.exitCode, 0) << r.err;
    }
    const auto bytes = [&](const char* f) { return io::readPng(sandbox.dir() / f).bytes(); };
    EXPECT_EQ(bytes("default.png"), bytes("one.png"));
    EXPECT_NE(bytes("four.png"), bytes("one.png"));
    const RunResult bad = sandbox.run({"render", "--samples", "3.5", "-o", "x.png"});
    EXPECT_NE(bad.exitCode, 0);
    EXPECT_NE(bad.err.find("--samples"), std::string::npos) << bad.err;
}

int lines(const std::string& text) {
    return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

TEST(RenderCli, SuspiciousScenesGetOneWarningLineAndStillRender) {
    Sandbox sandbox;
    const std::string light = R"("lights": [{"type": "point", "position": [0, 5, 5]}], )";
    sandbox.write("radians.json", std::string("{") + light +
                                      R"("camera": {"eye": [0, 0, 5], "target": [0, 0, 0],
                                         "fovY": 1.05}, "objects": [{"mesh": "sphere", "material": {}}]})");
    sandbox.write("dark.json", R"({"camera": {"eye": [0, 0, 5], "target": [0, 0, 0]},
                                   "objects": [{"mesh": "sphere", "material": {}}]})");
    sandbox.write("flat.json", R"({"camera": {"eye": [0, 0, 5], "target": [0, 0, 0]},
                                   "objects": [{"mesh": "sphere", "material": {"model": "constant"}}]})");
    const RunResult radians =
        sandbox.run({"render", "radians.json", "--size", "32x24", "-o", "r.png"});
    EXPECT_EQ(radians.exitCode, 0) << radians.err;
    EXPECT_EQ(lines(radians.err), 1) << radians.err;
    EXPECT_NE(radians.err.find("warning: radians.json: camera.fovY is 1.05 degrees"),
              std::string::npos)
        << radians.err;
    const RunResult dark = sandbox.run({"render", "dark.json", "--size", "32x24", "-o", "d.png"});
    EXPECT_EQ(dark.exitCode, 0) << dark.err;
    EXPECT_EQ(lines(dark.err), 1) << dark.err;
    EXPECT_NE(dark.err.find("no lights"), std::string::npos) << dark.err;
    // The constant model needs no light, so a scene of it without any is not suspicious.
    const RunResult flat = sandbox.run({"render", "flat.json", "--size", "32x24", "-o", "f.png"});
    EXPECT_EQ(flat.exitCode, 0) << flat.err;
    EXPECT_EQ(flat.err, "");
    const RunResult lecture = sandbox.run({"render", "--size", "32x24", "-o", "l.png"});
    EXPECT_EQ(lecture.err, "") << "the built-in scenes are above suspicion";
}

TEST(RenderCli, ChoicesListTheirValuesAndGuessOnlyWhenClose) {
    Sandbox sandbox;
    const RunResult far = sandbox.run({"render", "--tonemap", "filmic", "-o", "x.png"});
    EXPECT_NE(far.exitCode, 0);
    EXPECT_EQ(lines(far.err), 1) << far.err;
    EXPECT_NE(far.err.find("none, reinhard, aces"), std::string::npos) << far.err;
    EXPECT_EQ(far.err.find("did you mean"), std::string::npos) << "filmic is nothing like none";
    const RunResult near = sandbox.run({"render", "--tonemap", "reinhart", "-o", "x.png"});
    EXPECT_NE(near.err.find("did you mean 'reinhard'"), std::string::npos) << near.err;
    const RunResult range = sandbox.run({"render", "--exposure", "30", "-o", "x.png"});
    EXPECT_NE(range.err.find("--exposure 30 is out of range"), std::string::npos) << range.err;
    EXPECT_EQ(sandbox.files(), std::vector<std::string>{});
}

TEST(RenderCli, AnExistingOutputIsReplacedWhole) {
    Sandbox sandbox;
    sandbox.write("out.png", "old");
    const RunResult r = sandbox.run({"render", "triangle", "--size", "40x30", "-o", "out.png"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(io::readPng(sandbox.dir() / "out.png").width(), 40);
}

TEST(RenderCli, HelpAndListingsAreUseful) {
    Sandbox sandbox;
    const RunResult help = sandbox.run({"--help"});
    EXPECT_EQ(help.exitCode, 0);
    EXPECT_NE(help.out.find("render"), std::string::npos);
    const RunResult renderHelp = sandbox.run({"render", "--help"});
    EXPECT_EQ(renderHelp.exitCode, 0);
    EXPECT_NE(renderHelp.out.find("--shading"), std::string::npos);
    const RunResult scenes = sandbox.run({"scenes"});
    EXPECT_NE(scenes.out.find("four-spheres"), std::string::npos);
    EXPECT_NE(scenes.out.find("triangle"), std::string::npos);
    EXPECT_NE(scenes.out.find("compare-sphere"), std::string::npos);
    const RunResult models = sandbox.run({"models"});
    for (const char* name :
         {"cook-torrance", "strauss", "ward", "ashikhmin-shirley", "roughness", "alphaX", "nu"}) {
        EXPECT_NE(models.out.find(name), std::string::npos) << name;
    }
    EXPECT_NE(models.out.find("--preset: rs = 0.05"), std::string::npos) << models.out;
    EXPECT_NE(models.out.find("scene ambient = 0.2"), std::string::npos) << models.out;
    const RunResult unknown = sandbox.run({"rendr"});
    EXPECT_NE(unknown.exitCode, 0);
    EXPECT_NE(unknown.err.find("did you mean 'render'"), std::string::npos) << unknown.err;
}

} // namespace
} // namespace shadelab::testing
