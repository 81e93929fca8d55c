// SPDX-License-Identifier: MIT
// The shadow keys of SCENE_FORMAT.md ("Shadows"): what they read as, their defaults, the
// located one-line errors, and the round trip through the scene writer.

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "ErrorTestSupport.h"
#include "scene/SceneLoader.h"
#include "scene/SceneWriter.h"

namespace shadelab::scene {
namespace {

const std::string head = R"({"camera": {"eye": [0, 0, 5], "target": [0, 0, 0]},
)";
const std::string oneSphere = R"("objects": [{"mesh": "sphere", "material": {}}]})";

std::string withLights(const std::string& lights) {
    return head + R"("lights": [)" + lights + "],\n" + oneSphere;
}

std::string sun(bool casts = true) {
    return std::string(R"({"type": "directional", "direction": [0, -1, 0], "castsShadows": )") +
           (casts ? "true" : "false") + "}";
}

TEST(ShadowKeys, DefaultsMeanWhatAFileWithoutThemMeant) {
    const Scene scene =
        parseScene(withLights(R"({"type": "point", "position": [0, 3, 0]})"), "t.json", ".");
    EXPECT_FALSE(scene.lights.lights()[0].castsShadows);
    EXPECT_TRUE(scene.objects[0].castsShadows);
    EXPECT_FALSE(scene.castsShadows());
    EXPECT_EQ(scene.shadowMaps, ShadowMaps{});
    EXPECT_EQ(scene.shadowMaps.size, 2048);
    EXPECT_EQ(scene.shadowMaps.filter, ShadowFilter::Pcf);
    EXPECT_EQ(scene.shadowMaps.radius, 1.5f);
}

TEST(ShadowKeys, EveryLightTypeAndObjectReadsThem) {
    const std::string text =
        head +
        R"("lights": [{"type": "point", "position": [0, 3, 0], "castsShadows": true},
 {"type": "spot", "position": [0, 3, 0], "direction": [0, -1, 0], "castsShadows": true},
 {"type": "flashlight", "castsShadows": true}, )" +
        sun() + R"(],
"shadowMaps": {"size": 512, "filter": "hard", "radius": 0},
"objects": [{"mesh": "sphere", "castsShadows": false, "material": {}},
 {"mesh": "plane", "material": {}}]})";
    const Scene scene = parseScene(text, "t.json", ".");
    for (const Light& light : scene.lights.lights()) {
        EXPECT_TRUE(light.castsShadows);
    }
    EXPECT_TRUE(scene.castsShadows());
    EXPECT_FALSE(scene.objects[0].castsShadows);
    EXPECT_TRUE(scene.objects[1].castsShadows);
    EXPECT_EQ(scene.shadowMaps.size, 512);
    EXPECT_EQ(scene.shadowMaps.filter, ShadowFilter::Hard);
    EXPECT_EQ(scene.shadowMaps.radius, 0.0f);
}

TEST(ShadowKeys, AFifthShadowCastingLightIsAnErrorThatNamesIt) {
    const std::string text =
        withLights(sun() + ", " + sun() + ", " + sun(false) + ", " + sun() + ", " + sun() + ", " +
                   R"({"type": "point", "position": [0, 3, 0], "castsShadows": true})");
    expectError(
        text, at(text, "true", 5), "lights[5].castsShadows",
        {"light 5 is the 5th light that casts shadows", "at most 4", "\"castsShadows\": false"});
}

TEST(ShadowKeys, CastsShadowsMustBeTrueOrFalse) {
    const std::string text = withLights(R"({"type": "directional", "direction": [0, -1, 0],
 "castsShadows": "yes"})");
    expectError(text, at(text, "\"yes\""), "lights[0].castsShadows", {"expected true or false"});
    const std::string onObject =
        head + R"("objects": [{"mesh": "sphere", "castsShadows": 1, "material": {}}]})";
    expectError(onObject, at(onObject, "1,"), "objects[0].castsShadows",
                {"expected true or false"});
}

TEST(ShadowKeys, AGroupCastsNothingSoTheKeyGoesOnItsChildren) {
    const std::string text = head + R"("objects": [{"castsShadows": false,
 "children": [{"mesh": "sphere", "material": {}}]}]})";
    expectError(text, at(text, "\"castsShadows\""), "objects[0].castsShadows",
                {"a group", "not inherited", "on each child"});
}

TEST(ShadowKeys, MapSettingsOutOfRange) {
    const auto maps = [](const std::string& body) {
        return head + R"("shadowMaps": )" + body + ",\n" + oneSphere;
    };
    std::string text = maps(R"({"size": 1000})");
    expectError(text, at(text, "1000"), "shadowMaps.size",
                {"must be a power of two, got 1000", "use 512 or 1024"});
    text = maps(R"({"size": 128})");
    expectError(text, at(text, "128"), "shadowMaps.size", {"must be in [256, 8192]"});
    text = maps(R"({"filter": "soft"})");
    expectError(text, at(text, "\"soft\""), "shadowMaps.filter", {"unknown shadow filter 'soft'"});
    text = maps(R"({"radius": 9})");
    expectError(text, at(text, "9"), "shadowMaps.radius", {"got 9"});
    text = maps(R"({"sise": 512})");
    expectError(text, at(text, "\"sise\""), "shadowMaps.sise", {"size"});
    text = maps("2048");
    expectError(text, at(text, "2048"), "shadowMaps", {"expected an object"});
}

TEST(ShadowKeys, TheWriterSavesThemAndNothingElseWhenUnused) {
    const auto file = std::filesystem::temp_directory_path() / "shadelab-shadow-keys.json";
    std::ofstream(file) << head << R"("lights": [{"type": "directional", "direction": [0, -1, 0]}],
"objects": [{"mesh": "sphere", "material": {}}, {"mesh": "plane", "material": {}}]})";
    Scene scene = loadSceneFile(file);
    const std::string plain = sceneToJson(scene);
    EXPECT_EQ(plain.find("castsShadows"), std::string::npos) << plain;
    EXPECT_EQ(plain.find("shadowMaps"), std::string::npos) << plain;

    Light light = scene.lights.lights()[0];
    light.castsShadows = true;
    scene.lights.set(0, light);
    scene.objects[0].castsShadows = false;
    scene.shadowMaps = ShadowMaps{1024, ShadowFilter::Hard, 2.5f};
    const Scene back = parseScene(sceneToJson(scene), "saved.json", ".");
    EXPECT_TRUE(back.lights.lights()[0].castsShadows);
    EXPECT_FALSE(back.objects[0].castsShadows);
    EXPECT_TRUE(back.objects[1].castsShadows);
    EXPECT_EQ(back.shadowMaps, scene.shadowMaps);
    std::filesystem::remove(file);
}

} // namespace
} // namespace shadelab::scene
