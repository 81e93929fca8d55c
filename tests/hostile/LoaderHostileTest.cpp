// SPDX-License-Identifier: MIT
// Hostile scene files and OBJ files, read by the loader in-process: issue 12, items 1, 2, 4,
// 5, 6, 7 and 10. Each suite runs as its own CTest case under bounded.sh, with the time and
// address-space bound given in CMakeLists.txt: the quadratic or unbounded behaviour these
// inputs used to cause is caught there, not by a timed assertion.

#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "HostileSupport.h"
#include "geometry/Meshes.h"
#include "geometry/ObjText.h"
#include "scene/Budget.h"
#include "scene/SceneLoader.h"
#include "scene/Suggestions.h"
#include "scene/Text.h"

namespace shadelab::hostile {
namespace {

const std::string sphere = R"([{"mesh": "sphere", "material": {}}])";

// -- 1. nesting ---------------------------------------------------------------------------------

TEST(Nesting, HundredThousandBracketsAreRefusedAtTheLimit) {
    const std::string message = loadError(std::string(100000, '['));
    expectMessage(message, "bad.json:1:65: [0][0][0]", {"nested deeper than 64 levels"});
}

TEST(Nesting, DeepObjectsAreRefusedWithTheirPath) {
    std::string text;
    for (int i = 0; i < 100000; ++i) {
        text += "{\"a\":";
    }
    expectMessage(loadError(text), "bad.json:1:321: a.a.a.a", {"nested deeper than 64 levels"});
}

TEST(Nesting, SixtyFourLevelsAreStillParsed) {
    // The limit refuses depth 65, not less: this one fails later, for being no scene.
    const std::string message = loadError(std::string(64, '[') + std::string(64, ']'));
    expectMessage(message, "bad.json:1:1: (top level): expected a JSON object", {});
}

TEST(Nesting, ManyValuesUnderALongKeyCostMemoryLinearInTheFile) {
    // A 64 KB key above an array of a million numbers: a full path per value would be 64 GB.
    std::string numbers;
    for (int i = 0; i < 1000000; ++i) {
        numbers += i == 0 ? "0" : ",0";
    }
    const std::string key(65536, 'k');
    const std::string text =
        sceneWith(sphere, "\"materials\": {\"" + key + "\": {\"rd\": [" + numbers + "]}}");
    expectMessage(loadError(text),
                  "bad.json:2:", {"materials.kkkk", "\u2026.rd: expected a colour"});
}

// -- 2 and 6. OBJ files: ObjHostileTest.cpp ---------------------------------------------------

std::string objScene(const std::string& file) {
    return sceneWith(R"([{"mesh": {"file": ")" + file + R"("}, "material": {}}])");
}

// -- 4. "did you mean" --------------------------------------------------------------------------

TEST(Suggestions, AFiveMegabyteKeyGetsNoSuggestionAndIsCut) {
    const std::string key(5 * 1024 * 1024, 'k');
    const std::string message = loadError(sceneWith(sphere, "\"" + key + "\": 1"));
    expectMessage(message, "bad.json:2:1: kkkkkkkkkk",
                  {"\u2026: unknown key at the top level; valid keys here are: 'format'"});
    EXPECT_EQ(message.find("did you mean"), std::string::npos);
}

TEST(Suggestions, ALongUnknownNameIsCutInTheMessage) {
    const std::string name(100000, 'x');
    const std::string message =
        loadError(sceneWith(R"([{"mesh": "sphere", "material": {"model": ")" + name + "\"}}]"));
    expectMessage(message, "bad.json:2:", {"unknown model 'xxxx", "\u2026'"});
}

TEST(Suggestions, WellKnownSynonymsComeFirst) {
    const auto hint = [](const std::string& objects, const std::string& extra = "",
                         const std::string& camera = R"({"eye": [0, 0, 5], "target": [0, 0, 0]})") {
        return loadError(sceneWith(objects, extra, camera));
    };
    expectMessage(hint(R"([{"mesh": "sphere", "material": {"shininess": 40}}])"),
                  "bad.json:2:", {"material.shininess: unknown key", "did you mean 'h'?"});
    expectMessage(hint(R"([{"mesh": "sphere", "material": {"intensity": 1}}])"),
                  "bad.json:2:", {"did you mean 'rd'?"});
    expectMessage(
        hint(sphere, R"("lights": [{"type": "point", "position": [0,0,0], "colour": 1}])"),
        "bad.json:2:", {"lights[0].colour", "did you mean 'color'?"});
    expectMessage(
        hint(sphere, R"("lights": [{"type": "point", "position": [0,0,0], "intensity": 1}])"),
        "bad.json:2:", {"did you mean 'color'?"});
    expectMessage(hint(sphere, "", R"({"position": [0, 0, 5], "target": [0, 0, 0]})"),
                  "bad.json:1:", {"camera.position", "did you mean 'eye'?"});
    expectMessage(
        hint(
            R"([{"mesh": "sphere", "material": {}, "transform": [{"rotate": {"axis": [0,1,0], "angle": 5}}]}])"),
        "bad.json:2:", {"rotate.angle", "did you mean 'degrees'?"});
    expectMessage(hint(R"([{"mesh": "sphere", "material": {"model": "ggx"}}])"), "bad.json:2:",
                  {"did you mean 'cook-torrance'? (write \"model\": \"cook-torrance\", "
                   "\"distribution\": \"ggx\")"});
    expectMessage(hint(R"([{"mesh": "sphere", "material": {"shading": "smooth"}}])"),
                  "bad.json:2:", {"did you mean 'gouraud'?", "'phong' (per pixel)"});
}

TEST(Suggestions, SpellingStillWorks) {
    EXPECT_EQ(scene::nearestWord("materail", {"name", "mesh", "material"}), "material");
    EXPECT_EQ(scene::nearestWord(std::string(65, 'm'), {"material"}), "");
    // The longest word that may still get one, one letter from a candidate of its length.
    EXPECT_EQ(scene::nearestWord(std::string(64, 'm'), {std::string(63, 'm') + "x"}),
              std::string(63, 'm') + "x");
}

TEST(Suggestions, AThousandNamedMaterialsAreNotAllListed) {
    std::string materials = "\"materials\": {";
    for (int i = 0; i < 1000; ++i) {
        materials += std::string(i == 0 ? "" : ",") + "\"m" + std::to_string(i) + "\": {}";
    }
    const std::string message =
        loadError(sceneWith(R"([{"mesh": "sphere", "material": "m10000"}])", materials + "}"));
    expectMessage(message, "bad.json:3:", {"unknown material 'm10000'", "and 976 more"});
}

// -- 5. UTF-8 and control characters in messages -----------------------------------------------

TEST(Utf8, AStringCutInsideACharacterIsStillLocated) {
    // 36 ASCII bytes, then 'é' across bytes 36 and 37: the old 37-byte cut split it, and the
    // message became nlohmann's type_error.316 without a position.
    const std::string value = std::string(36, 'a') + "\xC3\xA9" + "bbb";
    const std::string message = loadError(sceneWith(
        sphere, "", R"({"eye": [0, 0, 5], "target": [0, 0, 0], "fovY": ")" + value + "\"}"));
    expectMessage(message,
                  "bad.json:1:60: camera.fovY: expected a number, got a string (\"" +
                      std::string(36, 'a') + "\xC3\xA9",
                  {"\u2026\")"});
}

TEST(Utf8, TruncationNeverSplitsACharacter) {
    const std::string text = "ab\xE2\x82\xAC"
                             "cd"; // "ab€cd"
    EXPECT_EQ(scene::truncateUtf8(text, 3), "ab\u2026");
    EXPECT_EQ(scene::truncateUtf8(text, 4), "ab\u2026");
    EXPECT_EQ(scene::truncateUtf8(text, 5), "ab\xE2\x82\xAC\u2026");
    EXPECT_EQ(scene::truncateUtf8(text, 7), text);
    EXPECT_EQ(scene::truncateUtf8(std::string(100, '\x80'), 10), std::string(7, '\x80') + "\u2026");
}

TEST(Utf8, ControlCharactersAreEscaped) {
    EXPECT_EQ(scene::escapeControls("a\x1b[31mb\nc\td\x7f\xff\xc2\x85"),
              "a\\e[31mb\\nc\\td\\x7f\\xff\\xc2\\x85");
    EXPECT_EQ(scene::escapeControls("caf\xC3\xA9 \xE2\x82\xAC"), "caf\xC3\xA9 \xE2\x82\xAC");
    const std::string message = loadError(sceneWith(sphere, "\"\\u001b[2J\\nboom\": 1"));
    expectMessage(message, "bad.json:2:1: [\"\\u001b[2J\\nboom\"]: unknown key", {});
}

// -- 7. the resource budget ---------------------------------------------------------------------

TEST(Budget, EightHugeSpheresAreRefusedBeforeAllocating) {
    std::string objects = "[";
    for (int i = 0; i < 8; ++i) {
        objects += std::string(i == 0 ? "" : ",") + R"({"mesh": {"type": "sphere", "slices": )" +
                   std::to_string(4096 - i) + R"(, "stacks": 4096}, "material": {}})";
    }
    expectMessage(loadError(sceneWith(objects + "]")), "bad.json:2:22: objects[0].mesh: ",
                  {"over the triangles budget: this asks for 33546240 triangles, and the scene "
                   "may use 20000000 in all",
                   "SHADELAB_MAX_TRIANGLES=N"});
}

class WithVariable {
public:
    WithVariable(const char* name, const char* value) : name_(name) { ::setenv(name, value, 1); }
    ~WithVariable() { ::unsetenv(name_); }

private:
    const char* name_;
};

TEST(Budget, AHugeTorusIsRefusedBeforeItIsBuilt) {
    expectMessage(
        loadError(sceneWith(
            R"([{"mesh": {"type": "torus", "rings": 4096, "sides": 4096}, "material": {}}])")),
        "bad.json:2:22: objects[0].mesh: over the triangles budget: this asks for 33554432 "
        "triangles",
        {});
}

TEST(Budget, TheTriangleBudgetCountsEveryObjectAndCanBeChanged) {
    const std::string two =
        R"([{"mesh": "sphere", "material": {}}, {"mesh": "sphere", "material": {}}])";
    {
        const WithVariable budget("SHADELAB_MAX_TRIANGLES", "5760");
        EXPECT_NO_THROW(scene::parseScene(sceneWith(two), "ok.json", "."));
    }
    const WithVariable budget("SHADELAB_MAX_TRIANGLES", "5759");
    expectMessage(loadError(sceneWith(two)),
                  "bad.json:2:58: objects[1].mesh: over the triangles budget",
                  {"asks for 2880 triangles", "may use 5759 in all"});
}

TEST(Budget, ObjectsAndLights) {
    {
        const WithVariable budget("SHADELAB_MAX_OBJECTS", "1");
        expectMessage(
            loadError(sceneWith(
                R"([{"mesh": "cube", "material": {}}, {"mesh": "cube", "material": {}}])")),
            "bad.json:2:12: objects: over the objects budget: this asks for 2 objects",
            {"SHADELAB_MAX_OBJECTS=N"});
    }
    std::string lights = "\"lights\": [";
    for (int i = 0; i < 17; ++i) {
        lights += std::string(i == 0 ? "" : ",") + R"({"type": "point", "position": [0,0,0]})";
    }
    expectMessage(loadError(sceneWith(sphere, lights + "]")),
                  "bad.json:2:11: lights: over the lights budget: this asks for 17 lights",
                  {"which cannot be raised"});
}

TEST(Budget, TexelsAreMeteredForTextures) {
    scene::BudgetMeter meter(scene::Budget{});
    EXPECT_FALSE(meter.spend(scene::Resource::Texels, 4096ull * 4096ull * 4ull));
    const auto over = meter.spend(scene::Resource::Texels, 1);
    ASSERT_TRUE(over);
    EXPECT_EQ(over->substr(0, 59), "over the texels budget: this asks for 1 texels, and the sce");
    EXPECT_NE(over->find("SHADELAB_MAX_TEXELS=N"), std::string::npos);
    // A hostile amount cannot wrap the sum around.
    scene::BudgetMeter fresh(scene::Budget{});
    EXPECT_FALSE(fresh.spend(scene::Resource::Triangles, 10));
    EXPECT_TRUE(fresh.spend(scene::Resource::Triangles, UINT64_MAX - 5));
}

TEST(Budget, TextureTexelsAreChargedBeforeTheImageIsMade) {
    const std::string checker =
        R"([{"mesh": "cube", "material": {"texture": {"checker": {"squares": [8, 8]}}}}])";
    {
        const WithVariable budget("SHADELAB_MAX_TEXELS", "4096");
        EXPECT_NO_THROW(scene::parseScene(sceneWith(checker), "ok.json", "."));
    }
    const WithVariable budget("SHADELAB_MAX_TEXELS", "4095");
    expectMessage(loadError(sceneWith(checker)),
                  "bad.json:2:66: objects[0].material.texture.checker: over the texels budget",
                  {"asks for 4096 texels", "SHADELAB_MAX_TEXELS=N"});
}

TEST(Budget, ABadVariableIsNamed) {
    const WithVariable budget("SHADELAB_MAX_OBJECTS", "lots");
    try {
        scene::Budget::fromEnvironment();
        FAIL() << "accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_STREQ(e.what(), "SHADELAB_MAX_OBJECTS must be a positive whole number, e.g. "
                               "SHADELAB_MAX_OBJECTS=10000");
    }
}

// -- 10. what is said about files ---------------------------------------------------------------

TEST(Wording, FilesThatAreNotRegularFiles) {
    ScratchDir dir;
    ASSERT_EQ(::mkfifo((dir.path() / "fifo.obj").c_str(), 0600), 0);
    std::filesystem::create_directory(dir.path() / "folder.obj");
    std::filesystem::create_symlink("loop.obj", dir.path() / "loop.obj");
    const std::string prefix = "bad.json:2:31: objects[0].mesh.file: ";
    expectMessage(loadError(objScene("/dev/zero"), dir.path()),
                  prefix + "mesh file /dev/zero is not a regular file (a character device); "
                           "give the path of an OBJ file",
                  {});
    expectMessage(loadError(objScene("fifo.obj"), dir.path()), prefix + "mesh file ",
                  {"fifo.obj is not a regular file (a FIFO)"});
    expectMessage(loadError(objScene("folder.obj"), dir.path()), prefix + "mesh file ",
                  {"folder.obj is not a regular file (a directory)"});
    expectMessage(loadError(objScene("loop.obj"), dir.path()), prefix + "cannot read mesh file ",
                  {"loop.obj: too many levels of symbolic links; check the path"});
    expectMessage(loadError(objScene(std::string(300, 'n') + ".obj"), dir.path()),
                  prefix + "cannot read mesh file ",
                  {"\u2026: file name too long; check the path"});
    expectMessage(loadError(objScene("none.obj"), dir.path()),
                  prefix + "mesh file not found: ", {"none.obj; check the path"});
}

TEST(Wording, TextureFilesThatAreNotRegularFiles) {
    ScratchDir dir;
    ASSERT_EQ(::mkfifo((dir.path() / "fifo.png").c_str(), 0600), 0);
    std::filesystem::create_symlink("loop.png", dir.path() / "loop.png");
    const auto textured = [](const std::string& file) {
        return sceneWith(R"([{"mesh": "cube", "material": {"texture": {"file": ")" + file +
                         R"("}}}])");
    };
    expectMessage(loadError(textured("fifo.png"), dir.path()),
                  "bad.json:2:63: objects[0].material.texture.file: texture ",
                  {"fifo.png is not a regular file (a FIFO)"});
    expectMessage(loadError(textured("loop.png"), dir.path()),
                  "bad.json:2:63: objects[0].material.texture.file: cannot read texture ",
                  {"loop.png: too many levels of symbolic links"});
}

TEST(Wording, SceneFilesThatAreNotRegularFiles) {
    ScratchDir dir;
    ASSERT_EQ(::mkfifo((dir.path() / "fifo.json").c_str(), 0600), 0);
    std::filesystem::create_symlink("loop.json", dir.path() / "loop.json");
    const auto error = [](const std::filesystem::path& file) {
        try {
            scene::loadScene(file.string());
        } catch (const scene::SceneError& e) {
            return std::string(e.what());
        }
        return std::string("loaded");
    };
    EXPECT_EQ(error("/dev/zero"),
              "/dev/zero: cannot read scene file: is not a regular file (a character device); "
              "check the path");
    EXPECT_EQ(error(dir.path() / "fifo.json"),
              (dir.path() / "fifo.json").string() +
                  ": cannot read scene file: is not a regular file (a FIFO); check the path");
    EXPECT_EQ(error(dir.path() / "loop.json"),
              (dir.path() / "loop.json").string() +
                  ": cannot read scene file: too many levels of symbolic links; check the path");
    const std::string longName = std::string(300, 'n') + ".json";
    EXPECT_EQ(error(longName),
              longName + ": cannot read scene file: file name too long; check the path");
}

TEST(Wording, SceneFileSizeIsCapped) {
    ScratchDir dir;
    const std::filesystem::path file = dir.write("huge.json", "");
    std::filesystem::resize_file(file, scene::maxSceneFileBytes + 1);
    try {
        scene::loadSceneFile(file);
        FAIL() << "loaded";
    } catch (const scene::SceneError& e) {
        EXPECT_EQ(std::string(e.what()),
                  file.string() + ": cannot read scene file: is larger than 16 MiB, the limit "
                                  "for this kind of file; split it or use fewer objects");
    }
}

} // namespace
} // namespace shadelab::hostile
