// SPDX-License-Identifier: MIT
// The environment light's key (docs/scene-format.md, "Environment light"): off without it,
// its intensity, the located one-line errors, and the round trip through the scene writer.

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
const std::string gradient = R"("sky": {"gradient": {}},
)";
const std::string oneSphere = R"("objects": [{"mesh": "sphere", "material": {}}]})";

std::string withEnvironment(const std::string& environment, bool sky = true) {
    return head + (sky ? gradient : "") + R"("environmentLight": )" + environment + ",\n" +
           oneSphere;
}

TEST(EnvironmentKeys, OffWithoutTheKeyEvenUnderASky) {
    const Scene scene = parseScene(head + gradient + oneSphere, "t.json", ".");
    EXPECT_FALSE(scene.environmentLight.has_value());
    EXPECT_FALSE(scene.environmentLightOn());
}

TEST(EnvironmentKeys, IntensityDefaultsToOne) {
    const Scene plain = parseScene(withEnvironment("{}"), "t.json", ".");
    ASSERT_TRUE(plain.environmentLight.has_value());
    EXPECT_EQ(plain.environmentLight->intensity, 1.0f);
    EXPECT_TRUE(plain.environmentLightOn());
    const Scene bright = parseScene(withEnvironment(R"({"intensity": 2.5})"), "t.json", ".");
    EXPECT_EQ(bright.environmentLight->intensity, 2.5f);
}

TEST(EnvironmentKeys, BadValuesAreOneLocatedLine) {
    std::string text = withEnvironment(R"({"intensity": -1})");
    expectError(text, at(text, "-1"), "environmentLight.intensity", {"got -1"});
    text = withEnvironment(R"({"intensity": 17})");
    expectError(text, at(text, "17"), "environmentLight.intensity", {"16", "got 17"});
    text = withEnvironment(R"({"intensity": "bright"})");
    expectError(text, at(text, "\"bright\""), "environmentLight.intensity", {"number"});
    text = withEnvironment(R"({"intensty": 1})");
    expectError(text, at(text, "\"intensty\""), "environmentLight.intensty", {"intensity"});
    text = withEnvironment("1");
    expectError(text, at(text, "1,"), "environmentLight", {"expected an object"});
}

TEST(EnvironmentKeys, WithoutASkyTheFileIsRefused) {
    const std::string text = withEnvironment(R"({"intensity": 1})", false);
    expectError(text, at(text, "{\"intensity\""), "environmentLight",
                {"needs a sky", "add \"sky\"", "or remove \"environmentLight\""});
}

TEST(EnvironmentKeys, TheWriterSavesItAsTheSceneHasIt) {
    const auto file = std::filesystem::temp_directory_path() / "shadelab-environment-keys.json";
    std::ofstream(file) << head << gradient << oneSphere;
    Scene scene = loadSceneFile(file);
    EXPECT_EQ(sceneToJson(scene).find("environmentLight"), std::string::npos);
    scene.environmentLight = EnvironmentLight{.intensity = 0.75f};
    Scene back = parseScene(sceneToJson(scene), "saved.json", ".");
    ASSERT_TRUE(back.environmentLight.has_value());
    EXPECT_EQ(back.environmentLight->intensity, 0.75f);
    // Switched off in the viewer, it saves as a scene without it.
    scene.environmentLight->on = false;
    EXPECT_EQ(sceneToJson(scene).find("environmentLight"), std::string::npos);
    std::filesystem::remove(file);
}

} // namespace
} // namespace shadelab::scene
