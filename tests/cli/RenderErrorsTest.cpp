// SPDX-License-Identifier: MIT
// `shadelab render` on bad input, as SCENE_FORMAT.md's contract says: a non-zero exit, one line
// on stderr that says what is wrong and where, and no output file (an existing one untouched).

#include <algorithm>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "RunShadelab.h"

namespace shadelab::testing {
namespace {

// A valid scene with one line replaced, so each case breaks exactly one thing.
std::string
sceneWith(const std::string& objectsLine,
          const std::string& cameraLine = R"("camera": {"eye": [0, 0, 5], "target": [0, 0, 0]},)",
          const std::string& extraLine = "") {
    return "{\n  \"format\": 1,\n  " + cameraLine + "\n  " + extraLine + "\n  " + objectsLine +
           "\n}\n";
}
const std::string goodObjects = R"("objects": [{"mesh": "sphere", "material": {}}])";

struct BadInput {
    const char* name;
    std::string sceneText;             // written to bad.json; empty: no file
    std::vector<std::string> args;     // after "render"
    std::vector<std::string> expected; // substrings of the one error line
};

std::vector<BadInput> badInputs() {
    const std::vector<std::string> scene{"bad.json", "-o", "out.png"};
    auto withArgs = [](std::vector<std::string> extra) {
        std::vector<std::string> a{"bad.json", "-o", "out.png"};
        a.insert(a.end(), extra.begin(), extra.end());
        return a;
    };
    return {
        {"SyntaxMissingBrace",
         "{\n  \"format\": 1,\n  \"camera\": {\"eye\": [0,0,5]\n",
         scene,
         {"bad.json:", "syntax error"}},
        {"SyntaxTrailingComma", sceneWith(goodObjects + ","), scene, {"bad.json:6:1", "syntax"}},
        {"NotJsonAtAll", "hello", scene, {"bad.json:1:", "valid JSON"}},
        {"WrongTypeFovY",
         sceneWith(goodObjects,
                   R"("camera": {"eye": [0,0,5], "target": [0,0,0], "fovY": "wide"},)"),
         scene,
         {"bad.json:3:", "camera.fovY", "number"}},
        {"FovYOutOfRange",
         sceneWith(goodObjects, R"("camera": {"eye": [0,0,5], "target": [0,0,0], "fovY": 180},)"),
         scene,
         {"bad.json:3:", "camera.fovY"}},
        {"NearNotBelowFar",
         sceneWith(goodObjects,
                   R"("camera": {"eye": [0,0,5], "target": [0,0,0], "near": 10, "far": 1},)"),
         scene,
         {"bad.json:3:", "camera.far", "near"}},
        {"EyeEqualsTarget",
         sceneWith(goodObjects, R"("camera": {"eye": [1,2,3], "target": [1,2,3]},)"),
         scene,
         {"bad.json:3:", "camera.target"}},
        {"UpParallelToView",
         sceneWith(goodObjects, R"("camera": {"eye": [0,5,0], "target": [0,0,0], "up": [0,1,0]},)"),
         scene,
         {"bad.json:3:", "camera.up", "parallel"}},
        {"MissingCamera",
         "{\n  \"objects\": [{\"mesh\": \"sphere\", \"material\": {}}]\n}\n",
         scene,
         {"bad.json:1:1", "camera"}},
        {"MissingTexture",
         sceneWith(
             R"("objects": [{"mesh": "sphere", "material": {"texture": {"file": "no.png"}}}])"),
         scene,
         {"bad.json:5:67", "objects[0].material.texture.file", "texture not found"}},
        {"SpotInnerAboveOuter",
         sceneWith(
             goodObjects, R"("camera": {"eye": [0, 0, 5], "target": [0, 0, 0]},)",
             R"("lights": [{"type": "spot", "position": [0, 3, 0], "direction": [0, -1, 0], "innerDegrees": 25},)"
             R"( {"type": "point", "position": [1, 1, 1]}],)"),
         scene,
         {"bad.json:4:95", "lights[0].innerDegrees", "more than outerDegrees 20"}},
        {"UnknownSkyType",
         sceneWith(goodObjects, R"("camera": {"eye": [0, 0, 5], "target": [0, 0, 0]},)",
                   R"("sky": {"stars": {}},)"),
         scene,
         {"bad.json:4:", "sky.stars", "unknown sky type"}},
        {"UnknownTopLevelKey",
         sceneWith(goodObjects, R"("camera": {"eye": [0,0,5], "target": [0,0,0]},)",
                   R"("backround": [0,0,0],)"),
         scene,
         {"bad.json:4:", "backround", "did you mean 'background'"}},
        {"UnknownMaterialKey",
         sceneWith(R"("objects": [{"mesh": "sphere", "material": {"shinyness": 3}}])"),
         scene,
         {"bad.json:5:", "objects[0].material.shinyness", "did you mean"}},
        {"UnknownModel",
         sceneWith(R"("objects": [{"mesh": "sphere", "material": {"model": "phongg"}}])"),
         scene,
         {"bad.json:5:", "objects[0].material.model", "phong"}},
        {"UnknownShading",
         sceneWith(R"("objects": [{"mesh": "sphere", "material": {"shading": "smooth"}}])"),
         scene,
         {"bad.json:5:", "objects[0].material.shading"}},
        {"NegativeShininess",
         sceneWith(R"("objects": [{"mesh": "sphere", "material": {"h": -3}}])"),
         scene,
         {"bad.json:5:", "objects[0].material.h", "-3"}},
        {"UnknownMeshName",
         sceneWith(R"("objects": [{"mesh": "sphear", "material": {}}])"),
         scene,
         {"bad.json:5:", "objects[0].mesh", "sphere"}},
        {"MissingMeshFile",
         sceneWith(R"("objects": [{"mesh": {"file": "models/none.obj"}, "material": {}}])"),
         scene,
         {"bad.json:5:", "objects[0].mesh", "none.obj"}},
        {"MeshFileIndexOutOfRange",
         sceneWith(R"("objects": [{"mesh": {"file": "broken.obj"}, "material": {}}])"),
         scene,
         {"bad.json:5:", "objects[0].mesh", "broken.obj", "line 2: the face uses vertex 200000"}},
        {"UnknownMaterialReference",
         sceneWith(R"("objects": [{"mesh": "sphere", "material": "gold"}])"),
         scene,
         {"bad.json:5:", "objects[0].material", "gold"}},
        {"NoObjects", sceneWith(R"("objects": [])"), scene, {"bad.json:5:", "objects"}},
        {"ZeroScale",
         sceneWith(
             R"("objects": [{"mesh": "sphere", "material": {}, "transform": [{"scale": 0}]}])"),
         scene,
         {"bad.json:5:", "objects[0].transform[0].scale"}},
        {"ZeroRotationAxis",
         sceneWith(
             R"("objects": [{"mesh": "sphere", "material": {}, "transform": [{"rotate": {"axis": [0,0,0], "degrees": 5}}]}])"),
         scene,
         {"bad.json:5:", "objects[0].transform[0].rotate.axis"}},
        {"AllZeroAttenuation",
         sceneWith(
             goodObjects, R"("camera": {"eye": [0,0,5], "target": [0,0,0]},)",
             R"("lights": [{"type": "point", "position": [0,0,0], "attenuation": [0,0,0]}],)"),
         scene,
         {"bad.json:4:", "lights[0].attenuation"}},
        {"ZeroLightDirection",
         sceneWith(goodObjects, R"("camera": {"eye": [0,0,5], "target": [0,0,0]},)",
                   R"("lights": [{"type": "directional", "direction": [0,0,0]}],)"),
         scene,
         {"bad.json:4:", "lights[0].direction"}},
        {"UnknownLightType",
         sceneWith(goodObjects, R"("camera": {"eye": [0,0,5], "target": [0,0,0]},)",
                   R"("lights": [{"type": "spott"}],)"),
         scene,
         {"bad.json:4:", "lights[0].type"}},
        {"UnknownFormatRevision",
         "{\n  \"format\": 2,\n  \"camera\": {\"eye\": [0,0,5], \"target\": [0,0,0]},\n  " +
             goodObjects + "\n}\n",
         scene,
         {"bad.json:2:", "format"}},
        {"SizeZero",
         sceneWith(goodObjects, R"("camera": {"eye": [0,0,5], "target": [0,0,0]},)",
                   R"("size": [0, 10],)"),
         scene,
         {"bad.json:4:", "size"}},
        {"MissingSceneFile",
         "",
         {"missing.json", "-o", "out.png"},
         {"missing.json", "cannot read"}},
        {"UnknownBuiltinScene",
         "",
         {"four-sphere", "-o", "out.png"},
         {"four-sphere", "four-spheres"}},
        {"OutputDirectoryMissing",
         sceneWith(goodObjects),
         {"bad.json", "-o", "no/such/dir/out.png", "--size", "8x8"},
         {"no/such/dir/out.png", "does not exist"}},
        {"OutputIsADirectory",
         sceneWith(goodObjects),
         {"bad.json", "-o", ".", "--size", "8x8"},
         {"is a directory", "give a file name"}},
        {"OutputNotPng",
         sceneWith(goodObjects),
         {"bad.json", "-o", "out.txt", "--size", "8x8"},
         {"render: error: -o 'out.txt' must end in .png"}},
        {"UsageErrorsNameTheCommand",
         sceneWith(goodObjects),
         {"bad.json", "--model", "phogn"},
         {"shadelab render: error: --model 'phogn'", "did you mean 'phong'"}},
        {"BadSizeOption",
         sceneWith(goodObjects),
         withArgs({"--size", "64by48"}),
         {"--size", "WIDTHxHEIGHT"}},
        {"SizeOverTheLimit",
         sceneWith(goodObjects),
         withArgs({"--size", "100000x10"}),
         {"--size", "out of range"}},
        {"UnknownModelOption",
         sceneWith(goodObjects),
         withArgs({"--model", "blin"}),
         {"--model", "blinn"}},
        {"UnknownShadingOption",
         sceneWith(goodObjects),
         withArgs({"--shading", "gourand"}),
         {"--shading", "gouraud"}},
        {"UnknownOption",
         sceneWith(goodObjects),
         withArgs({"--colour", "red"}),
         {"--colour", "unknown option"}},
        {"BadTimeOption",
         sceneWith(goodObjects),
         withArgs({"--time", "soon"}),
         {"--time", "not a number"}},
    };
}

// Names the case in gtest's output instead of dumping its bytes.
void PrintTo(const BadInput& bad, std::ostream* os) {
    *os << bad.name;
}

class RenderRejects : public ::testing::TestWithParam<BadInput> {};

TEST_P(RenderRejects, WithOneClearLineAndNoFile) {
    const BadInput& bad = GetParam();
    Sandbox sandbox;
    if (!bad.sceneText.empty()) {
        sandbox.write("bad.json", bad.sceneText);
        sandbox.write("broken.obj", "v 0 0 0\nf 1 200000 300000\n");
    }
    const std::vector<std::string> before = sandbox.files();
    std::vector<std::string> args{"render"};
    args.insert(args.end(), bad.args.begin(), bad.args.end());
    const RunResult r = sandbox.run(args);

    EXPECT_NE(r.exitCode, 0);
    ASSERT_FALSE(r.err.empty());
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;
    for (const std::string& part : bad.expected) {
        EXPECT_NE(r.err.find(part), std::string::npos) << "missing '" << part << "' in: " << r.err;
    }
    EXPECT_EQ(sandbox.files(), before) << "a failed render must write nothing";
}

INSTANTIATE_TEST_SUITE_P(BadInputs, RenderRejects, ::testing::ValuesIn(badInputs()),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(RenderErrors, AnExistingOutputIsLeftUntouched) {
    Sandbox sandbox;
    sandbox.write("out.png", "the old picture");
    sandbox.write("bad.json",
                  sceneWith(R"("objects": [{"mesh": "sphere", "material": {"h": -1}}])"));
    const RunResult r = sandbox.run({"render", "bad.json", "-o", "out.png"});
    EXPECT_NE(r.exitCode, 0);
    EXPECT_EQ(sandbox.read("out.png"), "the old picture");
    EXPECT_EQ(sandbox.files(), (std::vector<std::string>{"bad.json", "out.png"}));
}

} // namespace
} // namespace shadelab::testing
