// SPDX-License-Identifier: MIT
// `shadelab render MODEL` and `view MODEL`: a model file alone, in the default scene that
// docs/scene-format.md ("A model file alone") documents. The scene written here by hand from
// that page must draw the same pixels as the one the program makes.

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "RunShadelab.h"
#include "io/PngFile.h"

namespace shadelab::testing {
namespace {

const std::filesystem::path data = SHADELAB_TEST_DATA;

std::string number(double value) {
    char text[64];
    std::snprintf(text, sizeof text, "%.17g", value);
    return text;
}

std::string vec(double x, double y, double z) {
    return "[" + number(x) + ", " + number(y) + ", " + number(z) + "]";
}

// The page's default scene, written out for a model whose drawn box is [low, high]: the camera
// looks at the box's centre along -(1, 1, 2), from 1.1 r / sin(20 degrees) away (r: half the
// box's diagonal), fovY 40, near 1 % of that distance, far 4 r beyond it.
std::string documentedDefault(const std::filesystem::path& model, const double low[3],
                              const double high[3]) {
    const double c[3] = {(low[0] + high[0]) / 2, (low[1] + high[1]) / 2, (low[2] + high[2]) / 2};
    const double r = std::sqrt((high[0] - low[0]) * (high[0] - low[0]) +
                               (high[1] - low[1]) * (high[1] - low[1]) +
                               (high[2] - low[2]) * (high[2] - low[2])) /
                     2;
    const double distance = 1.1 * r / std::sin(20.0 * std::acos(-1.0) / 180.0);
    const double d = distance / std::sqrt(6.0);
    const std::string stem = model.stem().string();
    return R"({"format": 1, "name": ")" + stem +
           R"(", "size": [1280, 720], "background": [0.08, 0.09, 0.12],
  "colorSpace": "srgb", "ambient": 0.15,
  "camera": {"eye": )" +
           vec(c[0] + d, c[1] + d, c[2] + 2 * d) + R"(, "target": )" + vec(c[0], c[1], c[2]) +
           R"(, "up": [0, 1, 0], "fovY": 40, "near": )" + number(0.01 * distance) + R"(, "far": )" +
           number(distance + 4 * r) + R"(},
  "lights": [{"type": "directional", "direction": [1, -3, -3], "color": 0.9},
             {"type": "directional", "direction": [-3, -0.5, -1], "color": 0.35},
             {"type": "directional", "direction": [1, -2, 2], "color": 0.6}],
  "objects": [{"name": ")" +
           stem + R"(", "mesh": {"file": ")" + model.string() +
           R"("}, "material": {"model": "phong", "rd": 0.7, "rs": 0.3, "h": 32}}]})";
}

io::Image renderOf(const Sandbox& sandbox, const std::vector<std::string>& args,
                   const std::string& out) {
    std::vector<std::string> all{"render"};
    all.insert(all.end(), args.begin(), args.end());
    all.insert(all.end(), {"--size", "96x64", "-o", out});
    const RunResult r = sandbox.run(all);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    return io::readPng(sandbox.dir() / out);
}

// The glTF cube and the OBJ panel are the boxes [-1, 1]^3 and [-1, 1]^2 x {0}.
TEST(ModelAlone, AGlbAndAnObjAloneDrawTheDocumentedDefaultScene) {
    Sandbox sandbox;
    const double cubeLow[3] = {-1, -1, -1}, cubeHigh[3] = {1, 1, 1};
    const double panelLow[3] = {-1, -1, 0}, panelHigh[3] = {1, 1, 0};
    struct Case {
        std::filesystem::path model;
        const double* low;
        const double* high;
    };
    for (const Case& c : {Case{data / "gltf-models/cube.glb", cubeLow, cubeHigh},
                          Case{data / "obj-models/two-materials.obj", panelLow, panelHigh}}) {
        const io::Image alone = renderOf(sandbox, {c.model.string()}, "alone.png");
        sandbox.write("by-hand.json", documentedDefault(c.model, c.low, c.high));
        const io::Image byHand = renderOf(sandbox, {"by-hand.json"}, "by-hand.png");
        EXPECT_EQ(alone.bytes(), byHand.bytes()) << c.model;
        // Not an empty picture: the model covers a good part of the frame.
        int covered = 0;
        const io::Image background = renderOf(
            sandbox, {c.model.string(), "--model", "constant", "--set", "rd=0"}, "dark.png");
        for (std::size_t i = 0; i + 3 < background.bytes().size(); i += 4) {
            covered += background.bytes()[i] < 10 ? 1 : 0; // black model on the blue-grey
        }
        EXPECT_GT(covered, 96 * 64 / 10) << c.model;
    }
}

TEST(ModelAlone, TheNameOfTheModelNamesThePicture) {
    Sandbox sandbox;
    const RunResult r =
        sandbox.run({"render", (data / "gltf-models/cube.glb").string(), "--size", "32x24"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(sandbox.files(), (std::vector<std::string>{"cube.png"}));
}

TEST(ModelAlone, AMissingOrUnknownFileIsOneLineAndNoPicture) {
    Sandbox sandbox;
    sandbox.write("teapot.fbx", "Kaydara FBX Binary  \x00");
    for (const auto& [file, expected] :
         {std::pair{"duck.glb", "duck.glb: cannot read model file: no such file; check the path"},
          {"teapot.fbx", "teapot.fbx: is neither a scene file (JSON) nor a model file shadelab "
                         "reads; give a .json scene or an .obj, .gltf or .glb model"},
          {"teapot.stl", "teapot.stl: no such file; check the path (a scene .json, or a model "
                         ".obj, .gltf or .glb)"}}) {
        const RunResult r = sandbox.run({"render", file, "-o", "out.png"});
        EXPECT_EQ(r.exitCode, 1) << file;
        EXPECT_EQ(r.err, std::string("shadelab render: error: ") + expected + "\n");
    }
    EXPECT_EQ(sandbox.files(), (std::vector<std::string>{"teapot.fbx"}));
}

TEST(ModelAlone, ARefusedModelIsNamedWithoutTheSceneMadeAroundIt) {
    Sandbox sandbox;
    const std::filesystem::path model = data / "gltf-models/two-parents.gltf";
    const RunResult r = sandbox.run({"render", model.string(), "-o", "out.png"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_EQ(r.err, "shadelab render: error: " + model.string() +
                         ": nodes[2] has two parents; a glTF node tree gives each node one\n");
    EXPECT_TRUE(sandbox.files().empty());
}

TEST(ModelAlone, SaveSceneWritesAnEditableSceneOfTheSamePicture) {
    Sandbox sandbox;
    std::filesystem::create_directories(sandbox.dir() / "models");
    std::filesystem::copy_file(data / "gltf-models/cube.glb", sandbox.dir() / "models/cube.glb");
    const io::Image alone =
        renderOf(sandbox, {"models/cube.glb", "--save-scene", "edit.json"}, "alone.png");
    const std::string saved = sandbox.read("edit.json");
    // Relative to the saved file, so the folder can be sent on; named after the file.
    EXPECT_NE(saved.find(R"("file": "models/cube.glb")"), std::string::npos) << saved;
    EXPECT_NE(saved.find(R"("name": "edit")"), std::string::npos) << saved;
    EXPECT_EQ(renderOf(sandbox, {"edit.json"}, "saved.png").bytes(), alone.bytes());
    // A name that is not .json is refused before anything is drawn.
    const RunResult bad = sandbox.run({"render", "models/cube.glb", "--save-scene", "x.txt"});
    EXPECT_EQ(bad.exitCode, 2);
    EXPECT_FALSE(std::filesystem::exists(sandbox.dir() / "x.txt"));
}

TEST(ModelAlone, FileLightsUseTheModelsLightsInsteadOfTheDefaultOnes) {
    Sandbox sandbox;
    const std::filesystem::path model = data / "gltf-models/lights.gltf";
    const RunResult r = sandbox.run({"render", model.string(), "--file-lights", "--size", "64x48",
                                     "--save-scene", "lit.json", "-o", "lit.png"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const std::string saved = sandbox.read("lit.json");
    EXPECT_NE(saved.find(R"("useFileLights": true)"), std::string::npos) << saved;
    // No key, fill and rim: the model's own lights, which the writer leaves to the file.
    EXPECT_EQ(saved.find(R"("type")"), std::string::npos) << saved;
    EXPECT_NE(io::readPng(sandbox.dir() / "lit.png").bytes(),
              renderOf(sandbox, {model.string(), "--size", "64x48"}, "default.png").bytes());
}

} // namespace
} // namespace shadelab::testing
