// SPDX-License-Identifier: MIT
// Malformed spot lights, flashlights, textures and skies: each is one located line, like every
// other scene error (ErrorTestSupport.h).

#include <unistd.h>

#include <fstream>

#include <gtest/gtest.h>

#include "ErrorTestSupport.h"
#include "io/PngFile.h"

namespace shadelab::scene {
namespace {

// A folder of images for the texture and sky cases: good ones of 4x4 and 2x2, a 4x2 one,
// a "PNG" that is not one, and a directory with an image's name.
const std::filesystem::path& imageFolder() {
    static const std::filesystem::path folder = [] {
        const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                          ("shadelab-scene-errors-" + std::to_string(::getpid()));
        std::filesystem::create_directories(dir / "folder.png");
        io::writePng(dir / "good.png", io::Image(4, 4, io::Rgba{200, 100, 50, 255}));
        io::writePng(dir / "small.png", io::Image(2, 2));
        io::writePng(dir / "wide.png", io::Image(4, 2));
        std::ofstream(dir / "corrupt.png", std::ios::binary) << "\x89PNG\r\n\x1a\n not really";
        std::ofstream(dir / "notes.txt") << "hello";
        return dir;
    }();
    return folder;
}

void expectFileError(const std::string& text, const std::string& where, const std::string& path,
                     std::initializer_list<std::string> fragments) {
    expectError(text, where, path, fragments, imageFolder());
}

const std::string head = R"({"camera": {"eye": [0, 0, 5], "target": [0, 0, 0]},
)";
const std::string oneSphere = R"("objects": [{"mesh": "sphere", "material": {}}]})";

std::string withLight(const std::string& light) {
    return head + R"("lights": [)" + light + "],\n" + oneSphere;
}
std::string withTexture(const std::string& texture) {
    return head + R"("objects": [{"mesh": "sphere", "material": {"texture": )" + texture + "}}]}";
}
std::string withSky(const std::string& sky) {
    return head + R"("sky": )" + sky + ",\n" + oneSphere;
}

TEST(SemesterErrors, InnerConeWiderThanOuter) {
    const std::string text = withLight(
        R"({"type": "spot", "position": [0, 3, 0], "direction": [0, -1, 0], "innerDegrees": 30, "outerDegrees": 20})");
    expectError(text, at(text, "30"), "lights[0].innerDegrees",
                {"innerDegrees 30 is more than outerDegrees 20", "make inner <= outer"});
}

TEST(SemesterErrors, OuterConeOf90DegreesOrMore) {
    const std::string text = withLight(
        R"({"type": "spot", "position": [0, 3, 0], "direction": [0, -1, 0], "outerDegrees": 90})");
    expectError(text, at(text, "90"), "lights[0].outerDegrees",
                {"must be > 0 and < 90, got 90", "point light"});
}

TEST(SemesterErrors, OuterConeOfZero) {
    const std::string text = withLight(
        R"({"type": "spot", "position": [0, 3, 0], "direction": [0, -1, 0], "innerDegrees": 0, "outerDegrees": 0})");
    expectError(text, at(text, "0}"), "lights[0].outerDegrees", {"must be > 0 and < 90, got 0"});
}

// 95 is refused with the range that 90 is refused with: one range, stated the same each time.
TEST(SemesterErrors, OuterConeOf95StatesTheSameRange) {
    const std::string text = withLight(
        R"({"type": "spot", "position": [0, 3, 0], "direction": [0, -1, 0], "outerDegrees": 95})");
    expectError(text, at(text, "95"), "lights[0].outerDegrees",
                {"must be > 0 and < 90, got 95", "point light"});
    EXPECT_NO_THROW(parseScene(withLight(R"({"type": "spot", "position": [0, 3, 0], )"
                                         R"("direction": [0, -1, 0], "outerDegrees": 89.5})"),
                               "x.json", "."));
}

TEST(SemesterErrors, SpotWithoutDirection) {
    const std::string text = withLight(R"({"type": "spot", "position": [0, 3, 0]})");
    expectError(text, at(text, "{\"type\""), "lights[0]",
                {"missing required key 'direction'", "where the spot points"});
}

TEST(SemesterErrors, FlashlightWithAPosition) {
    const std::string text = withLight(R"({"type": "flashlight", "position": [0, 3, 0]})");
    expectError(text, at(text, "\"position\""), "lights[0].position",
                {"a flashlight has no 'position'", "the camera carries it", "\"spot\""});
}

TEST(SemesterErrors, FlashlightWithADirection) {
    const std::string text = withLight(R"({"type": "flashlight", "direction": [0, -1, 0]})");
    expectError(text, at(text, "\"direction\""), "lights[0].direction",
                {"a flashlight has no 'direction'"});
}

TEST(SemesterErrors, MissingTextureFile) {
    const std::string text = withTexture(R"({"file": "nowhere.png"})");
    expectFileError(text, at(text, "\"nowhere.png\""), "objects[0].material.texture.file",
                    {"texture not found", "nowhere.png", "relative to the scene file's folder"});
}

TEST(SemesterErrors, CorruptTextureFile) {
    const std::string text = withTexture(R"({"file": "corrupt.png"})");
    expectFileError(text, at(text, "\"corrupt.png\""), "objects[0].material.texture.file",
                    {"cannot read texture corrupt.png", "corrupt PNG", "valid PNG or JPEG"});
}

TEST(SemesterErrors, TextureThatIsNotAnImage) {
    const std::string text = withTexture(R"({"file": "notes.txt"})");
    expectFileError(text, at(text, "\"notes.txt\""), "objects[0].material.texture.file",
                    {"not a PNG or JPEG file"});
}

TEST(SemesterErrors, TextureThatIsADirectory) {
    const std::string text = withTexture(R"({"file": "folder.png"})");
    expectFileError(text, at(text, "\"folder.png\""), "objects[0].material.texture.file",
                    {"is not a regular file"});
}

TEST(SemesterErrors, CheckerWithZeroSquares) {
    const std::string text = withTexture(R"({"checker": {"squares": [8, 0]}})");
    expectError(text, at(text, "0]}}"), "objects[0].material.texture.checker.squares[1]",
                {"must be in [1, 1024], got 0"});
}

// "builtin:" names an image compiled into the binary, from any scene file and folder.
TEST(SemesterLoading, ABuiltinTextureLoadsFromAnywhere) {
    const Scene scene = parseScene(withTexture(R"({"file": "builtin:textures/ground.png"})"),
                                   "x.json", "/nonexistent");
    ASSERT_TRUE(scene.surfaceOf(0).texture);
    EXPECT_GT(scene.surfaceOf(0).texture.texture->image.width(), 0);
}

TEST(SemesterErrors, AnUnknownBuiltinTextureListsTheBuiltinFiles) {
    const std::string text = withTexture(R"({"file": "builtin:textures/grund.png"})");
    expectFileError(text, at(text, "\"builtin:"), "objects[0].material.texture.file",
                    {"'builtin:textures/grund.png' is not a built-in file",
                     "did you mean 'builtin:textures/ground.png'?", "the built-in files are: "});
}

TEST(SemesterErrors, TextureOfUnknownKind) {
    const std::string text = withTexture(R"({"chequer": {}})");
    expectError(text, at(text, "\"chequer\""), "objects[0].material.texture.chequer",
                {"unknown texture type 'chequer'", "did you mean 'checker'"});
}

TEST(SemesterErrors, NonPositiveUvScale) {
    const std::string text =
        head +
        R"("objects": [{"mesh": "plane", "material": {"texture": {"checker": {}}, "uvScale": [4, 0]}}]})";
    expectError(text, at(text, "0]}}"), "objects[0].material.uvScale[1]", {"must be > 0"});
}

TEST(SemesterErrors, UnknownSkyType) {
    const std::string text = withSky(R"({"skybox": {}})");
    expectError(text, at(text, "\"skybox\""), "sky.skybox",
                {"unknown sky type 'skybox'", "'gradient', 'cubemap', 'dome'"});
}

TEST(SemesterErrors, CubemapFaceNotSquare) {
    const std::string text = withSky(
        R"({"cubemap": {"px": "good.png", "nx": "good.png", "py": "wide.png", "ny": "good.png", "pz": "good.png", "nz": "good.png"}})");
    expectFileError(text, at(text, "\"wide.png\""), "sky.cubemap.py",
                    {"the cubemap face wide.png is 4x2", "every face must be square"});
}

TEST(SemesterErrors, CubemapFacesOfDifferentSizes) {
    const std::string text = withSky(
        R"({"cubemap": {"px": "good.png", "nx": "good.png", "py": "good.png", "ny": "small.png", "pz": "good.png", "nz": "good.png"}})");
    expectFileError(text, at(text, "\"small.png\""), "sky.cubemap.ny",
                    {"small.png is 2x2 but good.png is 4x4", "the same size"});
}

TEST(SemesterErrors, CubemapMissingAFace) {
    const std::string text = withSky(
        R"({"cubemap": {"px": "good.png", "nx": "good.png", "py": "good.png", "ny": "good.png", "pz": "good.png"}})");
    expectFileError(text, at(text, "{\"px\""), "sky.cubemap",
                    {"missing required key 'nz'", "needs all six"});
}

TEST(SemesterErrors, DomeImageMissing) {
    const std::string text = withSky(R"({"dome": {"file": "sky/dome.png"}})");
    expectFileError(text, at(text, "\"sky/dome.png\""), "sky.dome.file", {"dome image not found"});
}

TEST(SemesterErrors, GradientColourOutOfRange) {
    const std::string text = withSky(R"({"gradient": {"zenith": [0, 0, 2]}})");
    expectError(text, at(text, "2]"), "sky.gradient.zenith[2]", {"must be in [0, 1], got 2"});
}

// The flashlight takes its place from the camera at once, and follows it.
TEST(SemesterLoading, FlashlightSitsAtTheEye) {
    Scene scene =
        parseScene(withLight(R"({"type": "flashlight", "innerDegrees": 5, "outerDegrees": 9})"),
                   "t.json", ".");
    const Light& light = scene.lights.lights().at(0);
    EXPECT_EQ(light.type, LightType::Flashlight);
    EXPECT_EQ(light.position, glm::vec3(0, 0, 5));
    EXPECT_EQ(light.direction, glm::vec3(0, 0, -1));
    EXPECT_EQ(light.innerDegrees, 5.0f);
    scene.camera.lookAt({3, 0, 0}, {0, 0, 0});
    EXPECT_EQ(scene.lights.lights().at(0).position, glm::vec3(3, 0, 0));
    EXPECT_EQ(scene.lights.lights().at(0).direction, glm::vec3(-1, 0, 0));
    // A moved scene keeps following its own camera.
    Scene moved = std::move(scene);
    moved.camera.lookAt({0, 4, 0.001f}, {0, 0, 0});
    EXPECT_EQ(moved.lights.lights().at(0).position, glm::vec3(0, 4, 0.001f));
}

// Defaults: a spot's cone is 15 to 20 degrees; a textured material's rd is 1.
TEST(SemesterLoading, Defaults) {
    Scene scene = parseScene(
        head + R"("lights": [{"type": "spot", "position": [0, 2, 0], "direction": [0, -1, 0]}],
      "objects": [{"mesh": "sphere", "material": {"texture": {"checker": {}}}},
                  {"mesh": "sphere", "material": {"rd": 0.5, "texture": {"checker": {}}, "uvScale": [3, 2]}}]})",
        "t.json", ".");
    EXPECT_EQ(scene.lights.lights()[0].innerDegrees, 15.0f);
    EXPECT_EQ(scene.lights.lights()[0].outerDegrees, 20.0f);
    EXPECT_EQ(scene.materialOf(0).rd, glm::vec3(1.0f));
    EXPECT_EQ(scene.materialOf(1).rd, glm::vec3(0.5f));
    EXPECT_EQ(scene.surfaceOf(1).texture.uvScale, glm::vec2(3, 2));
    ASSERT_TRUE(scene.surfaceOf(0).texture);
    EXPECT_EQ(scene.surfaceOf(0).texture.texture->image.width(), 64); // 8 squares of 8 texels
}

} // namespace
} // namespace shadelab::scene
