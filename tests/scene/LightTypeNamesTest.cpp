// SPDX-License-Identifier: MIT
// The one list of light type names (scene/LightTypeNames.h): each type's name finds that type
// again, the names are the scene file's (docs/scene-format.md, "Lights"), and a name the file
// does not know finds none.

#include <set>
#include <string>

#include <gtest/gtest.h>

#include "scene/LightTypeNames.h"
#include "scene/SceneLoader.h"

namespace shadelab {
namespace {

using scene::LightType;

TEST(LightTypeNames, EachTypesNameFindsItAgainAndNamesDiffer) {
    std::set<std::string> seen;
    for (const LightType type :
         {LightType::Point, LightType::Directional, LightType::Spot, LightType::Flashlight}) {
        const std::string name(scene::lightTypeName(type));
        EXPECT_EQ(scene::findLightType(name), type) << name;
        seen.insert(name);
    }
    EXPECT_EQ(seen, (std::set<std::string>{"point", "directional", "spot", "flashlight"}));
    EXPECT_FALSE(scene::findLightType("sun").has_value());
    EXPECT_FALSE(scene::findLightType("Point").has_value());
}

TEST(LightTypeNames, TheLoaderReadsEachName) {
    const scene::Scene scene = scene::parseScene(R"({
      "camera": {"eye": [0, 0, 5], "target": [0, 0, 0]},
      "lights": [{"type": "point", "position": [0, 1, 0]},
                 {"type": "directional", "direction": [0, -1, 0]},
                 {"type": "spot", "position": [0, 2, 0], "direction": [0, -1, 0]},
                 {"type": "flashlight"}],
      "objects": [{"mesh": "sphere", "material": {"rd": 0.5}}]})",
                                                 "names", ".");
    const auto& lights = scene.lights.lights();
    ASSERT_EQ(lights.size(), 4u);
    EXPECT_EQ(lights[0].type, LightType::Point);
    EXPECT_EQ(lights[1].type, LightType::Directional);
    EXPECT_EQ(lights[2].type, LightType::Spot);
    EXPECT_EQ(lights[3].type, LightType::Flashlight);
}

} // namespace
} // namespace shadelab
