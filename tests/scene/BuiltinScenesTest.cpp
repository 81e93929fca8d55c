// SPDX-License-Identifier: MIT
// The semester's built-in scenes hold what issue 9 asks of them: the forest's plants, the
// night forest's fireflies with their lights, the solar system's nested orbits, the
// showcase's models, and the first triangle's spin.

#include <map>
#include <string>

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "lighting/Registry.h"
#include "scene/SceneLoader.h"

namespace shadelab::scene {
namespace {

int countMeshes(const Scene& scene, const std::string& prefix) {
    int count = 0;
    for (const Object& object : scene.objects) {
        count += object.meshLabel.rfind(prefix, 0) == 0 ? 1 : 0;
    }
    return count;
}

TEST(BuiltinScenes, EveryOneHasADescription) {
    for (const BuiltinScene& builtin : builtinScenes()) {
        EXPECT_FALSE(loadBuiltinScene(builtin.name).description.empty()) << builtin.name;
    }
}

TEST(BuiltinScenes, TheForestHasFiftyTreesFiftyBushesASunTheFlashlightAndASky) {
    const Scene forest = loadBuiltinScene("forest");
    EXPECT_GE(countMeshes(forest, "tree"), 50);
    EXPECT_GE(countMeshes(forest, "bush"), 50);
    EXPECT_TRUE(forest.sky);
    bool sun = false, flashlight = false;
    for (const Light& light : forest.lights.lights()) {
        sun = sun || light.type == LightType::Directional;
        flashlight = flashlight || light.type == LightType::Flashlight;
    }
    EXPECT_TRUE(sun);
    EXPECT_TRUE(flashlight);
    EXPECT_TRUE(forest.surfaceOf(0).texture) << "a textured ground";
    EXPECT_NE(forest.surfaceOf(0).texture.uvScale, glm::vec2(1.0f)) << "that repeats";
}

TEST(BuiltinScenes, TheNightForestsFirefliesCarryTheirLightsAlongClosedPaths) {
    Scene night = loadBuiltinScene("forest-night");
    int fireflies = 0;
    for (const Light& light : night.lights.lights()) {
        if (light.attachedTo < 0) {
            continue;
        }
        ++fireflies;
        const Object& firefly = night.objects[static_cast<std::size_t>(light.attachedTo)];
        EXPECT_EQ(night.materialOf(firefly).model, *lighting::findModel("constant")) << "it glows";
        const Transform::BezierPlacement path = firefly.transform.bezier(0.0);
        ASSERT_TRUE(path.path) << firefly.name;
        EXPECT_EQ(path.path->points().front(), path.path->points().back()) << "closed";
    }
    EXPECT_GE(fireflies, 4);
    // The lights move with their fireflies.
    const glm::vec3 at0 = night.lights.lights().back().position;
    night.placeAttachedLights(night.worldMatrices(2.0));
    EXPECT_NE(night.lights.lights().back().position, at0);
}

TEST(BuiltinScenes, TheSolarSystemsSunIsALightAndAMoonCirclesAPlanet) {
    const Scene solar = loadBuiltinScene("solar-system");
    const int sun = solar.objectIndex("sun");
    ASSERT_GE(sun, 0);
    ASSERT_FALSE(solar.lights.lights().empty());
    EXPECT_EQ(solar.lights.lights()[0].attachedTo, sun);
    EXPECT_EQ(solar.lights.lights()[0].type, LightType::Point);
    int planets = 0;
    for (const char* name : {"mercury", "venus", "earth", "mars", "jupiter"}) {
        planets += solar.objectIndex(name) >= 0 ? 1 : 0;
    }
    EXPECT_GE(planets, 4);
    // The moon's chain of parents reaches the earth's orbit: nested orbits.
    int ancestor = solar.objects[static_cast<std::size_t>(solar.objectIndex("moon"))].parent;
    int depth = 0;
    while (ancestor >= 0) {
        ++depth;
        ancestor = solar.objects[static_cast<std::size_t>(ancestor)].parent;
    }
    EXPECT_GE(depth, 3);
    EXPECT_TRUE(solar.objects[static_cast<std::size_t>(solar.objectIndex("comet"))]
                    .transform.bezier(0.0)
                    .path);
    // The planets move over time.
    const auto earth = static_cast<std::size_t>(solar.objectIndex("earth"));
    EXPECT_NE(solar.worldMatrices(0.0)[earth], solar.worldMatrices(3.0)[earth]);
}

TEST(BuiltinScenes, TheShowcaseUsesEveryModelTwiceOnTwentyObjects) {
    const Scene showcase = loadBuiltinScene("showcase");
    EXPECT_GE(showcase.objects.size(), 20u);
    std::map<lighting::ModelId, int> uses;
    int spinning = 0;
    for (const Object& object : showcase.objects) {
        ++uses[showcase.materialOf(object).model];
        spinning += object.transform.isDynamic() ? 1 : 0;
    }
    for (std::size_t m = 0; m < lighting::models().size(); ++m) {
        EXPECT_GE(uses[static_cast<lighting::ModelId>(m)], 2) << lighting::models()[m].name;
    }
    EXPECT_GE(spinning, 5);
}

TEST(BuiltinScenes, TheTriangleSpinsAtFiftyDegreesASecondAndStartsUnturned) {
    const Scene triangle = loadBuiltinScene("triangle");
    EXPECT_EQ(triangle.worldMatrices(0.0)[0], glm::mat4(1.0f));
    const glm::mat4 expected =
        glm::rotate(glm::mat4(1.0f), glm::radians(100.0f), glm::vec3(0.0f, 1.0f, 0.0f));
    const glm::mat4 at2 = triangle.worldMatrices(2.0)[0];
    for (int c = 0; c < 4; ++c) {
        for (int r = 0; r < 4; ++r) {
            EXPECT_NEAR(at2[c][r], expected[c][r], 1e-5f);
        }
    }
}

} // namespace
} // namespace shadelab::scene
