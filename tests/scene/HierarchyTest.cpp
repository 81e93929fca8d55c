// SPDX-License-Identifier: MIT
// The hierarchy of SCENE_FORMAT.md (children, groups, unique names, depth-first numbering) and
// lights attached to objects: what the loader builds, and its errors.

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "ErrorTestSupport.h"
#include "scene/SceneLoader.h"

namespace shadelab::scene {
namespace {

const std::string camera = R"("camera": {"eye": [0, 0, 5], "target": [0, 0, 0]})";

Scene load(const std::string& body) {
    return parseScene("{" + camera + ", " + body + "}", "t.json", ".");
}

std::string sceneText(const std::string& body) {
    return "{" + camera + ",\n" + body + "}";
}

// sun (group) > [earth > [moon], mars]; then a comet.
const std::string solar =
    R"("lights": [{"type": "point", "attachedTo": "moon", "position": [0, 1, 0]},
    {"type": "spot", "attachedTo": "earth", "direction": [1, 0, 0]}],
  "objects": [
    {"name": "sun", "transform": [{"spin": {"axis": [0, 1, 0], "degreesPerSecond": 90}}],
     "children": [
       {"name": "earth", "mesh": "sphere", "material": {"rd": 1},
        "transform": [{"translate": [4, 0, 0]}],
        "children": [{"name": "moon", "mesh": "cube", "material": {"rd": 1},
                      "transform": [{"translate": [1, 0, 0]}, {"scale": 0.25}]}]},
       {"name": "mars", "mesh": "sphere", "material": {"rd": 1},
        "transform": [{"translate": [6, 0, 0]}]}]},
    {"name": "comet", "mesh": "sphere", "material": {"rd": 1}}])";

void expectNear(const glm::vec3& a, const glm::vec3& b) {
    EXPECT_NEAR(a.x, b.x, 1e-5f);
    EXPECT_NEAR(a.y, b.y, 1e-5f);
    EXPECT_NEAR(a.z, b.z, 1e-5f);
}

TEST(Hierarchy, ObjectsAreNumberedDepthFirstWithTheirParents) {
    const Scene scene = load(solar);
    ASSERT_EQ(scene.objects.size(), 5u);
    const char* names[] = {"sun", "earth", "moon", "mars", "comet"};
    const int parents[] = {-1, 0, 1, 0, -1};
    for (std::size_t i = 0; i < 5; ++i) {
        EXPECT_EQ(scene.objects[i].name, names[i]);
        EXPECT_EQ(scene.objects[i].parent, parents[i]) << names[i];
    }
    EXPECT_FALSE(scene.objects[0].mesh) << "a group draws nothing";
    EXPECT_TRUE(scene.objects[2].mesh);
    EXPECT_EQ(scene.objectIndex("mars"), 3);
    EXPECT_EQ(scene.objectIndex("pluto"), -1);
}

TEST(Hierarchy, AChildIsCarriedByItsParentsMatrix) {
    const Scene scene = load(solar);
    // At t = 1 the sun has turned 90 degrees about +y: +x goes to -z.
    const std::vector<glm::mat4> world = scene.worldMatrices(1.0);
    expectNear(glm::vec3(world[1] * glm::vec4(0, 0, 0, 1)), {0, 0, -4});
    expectNear(glm::vec3(world[2] * glm::vec4(0, 0, 0, 1)), {0, 0, -5});
    expectNear(glm::vec3(world[2] * glm::vec4(1, 0, 0, 1)), {0, 0, -5.25f});
    expectNear(glm::vec3(world[3] * glm::vec4(0, 0, 0, 1)), {0, 0, -6});
    expectNear(glm::vec3(world[4] * glm::vec4(0, 0, 0, 1)), {0, 0, 0});
}

TEST(AttachedLights, StartOnTheirObjectAndFollowItEveryFrame) {
    Scene scene = load(solar);
    ASSERT_EQ(scene.lights.lights().size(), 2u);
    EXPECT_EQ(scene.lights.lights()[0].attachedTo, 2);
    EXPECT_EQ(scene.lights.lights()[1].attachedTo, 1);
    // t = 0: the moon at (5, 0, 0) scaled by 0.25, so its local (0, 1, 0) is 0.25 above it.
    expectNear(scene.lights.lights()[0].position, {5, 0.25f, 0});
    expectNear(scene.lights.lights()[1].position, {4, 0, 0});
    expectNear(scene.lights.lights()[1].direction, {1, 0, 0});

    int notifications = 0;
    const Subscription token =
        scene.lights.subscribe([&notifications](const LightsState&) { ++notifications; });
    notifications = 0; // subscribing delivers the current state once
    scene.placeAttachedLights(scene.worldMatrices(1.0));
    EXPECT_EQ(notifications, 1);
    expectNear(scene.lights.lights()[0].position, {0, 0.25f, -5});
    expectNear(scene.lights.lights()[1].position, {0, 0, -4});
    expectNear(scene.lights.lights()[1].direction, {0, 0, -1});
    // The same frame again moves nothing, so nothing is uploaded.
    scene.placeAttachedLights(scene.worldMatrices(1.0));
    EXPECT_EQ(notifications, 1);
}

TEST(AttachedLights, ASpotsDirectionIsNormalisedAfterAScale) {
    Scene scene = load(R"("lights": [{"type": "spot", "attachedTo": "lamp", "position": [0, 0, 0],
        "direction": [0, -1, 1]}],
      "objects": [{"name": "lamp", "mesh": "cube", "material": {"rd": 1},
                   "transform": [{"scale": [1, 1, 3]}]}])");
    const glm::vec3 d = scene.lights.lights()[0].direction;
    expectNear(d, glm::normalize(glm::vec3(0, -1, 3)));
}

TEST(HierarchyErrors, ChildrenMustBeAList) {
    const std::string text = sceneText(R"("objects": [{"mesh": "sphere", "material": {"rd": 1},
      "children": {"mesh": "cube"}}])");
    expectError(text, at(text, "{\"mesh\": \"cube\"}"), "objects[0].children",
                {"expected a list of objects"});
}

TEST(HierarchyErrors, AGroupWithNothingInItIsAnError) {
    const std::string text = sceneText(R"("objects": [{"name": "empty", "children": []}])");
    expectError(text, at(text, "[]"), "objects[0].children", {"nothing in it", "add an object"});
    const std::string bare = sceneText(R"("objects": [{"name": "bare"}])");
    expectError(bare, at(bare, "{\"name\""), "objects[0]", {"\"mesh\"", "children"});
}

TEST(HierarchyErrors, AGroupHasNoMaterial) {
    const std::string text = sceneText(R"("objects": [{"material": {"rd": 1},
      "children": [{"mesh": "cube", "material": {"rd": 1}}]}])");
    expectError(text, at(text, "\"material\""), "objects[0].material", {"group", "draws nothing"});
}

TEST(HierarchyErrors, NamesAreUniqueInTheWholeScene) {
    const std::string text = sceneText(R"("objects": [
      {"name": "a", "mesh": "cube", "material": {"rd": 1},
       "children": [{"name": "b", "mesh": "cube", "material": {"rd": 1}}]},
      {"name": "b", "mesh": "cube", "material": {"rd": 1}}])");
    expectError(text, at(text, "\"b\"", 2), "objects[1].name",
                {"'b' is already object 1's", "unique"});
}

TEST(HierarchyErrors, AnUnknownKeyInAChildIsLocated) {
    const std::string text = sceneText(R"("objects": [{"name": "g",
      "children": [{"mesh": "cube", "material": {"rd": 1}, "chlidren": []}]}])");
    expectError(text, at(text, "\"chlidren\""), "objects[0].children[0].chlidren",
                {"did you mean 'children'"});
}

TEST(AttachedLightErrors, AnUnknownObjectGetsTheNearestName) {
    const std::string text = sceneText(R"("lights": [{"type": "point", "attachedTo": "fireflu"}],
      "objects": [{"name": "firefly", "mesh": "sphere", "material": {"rd": 1}}])");
    expectError(text, at(text, "\"fireflu\""), "lights[0].attachedTo",
                {"unknown object 'fireflu'", "did you mean 'firefly'"});
}

TEST(AttachedLightErrors, OnlyPointAndSpotLightsRide) {
    const std::string text =
        sceneText(R"("lights": [{"type": "directional", "direction": [0, -1, 0],
      "attachedTo": "x"}], "objects": [{"name": "x", "mesh": "sphere", "material": {"rd": 1}}])");
    expectError(text, at(text, "\"attachedTo\""), "lights[0].attachedTo",
                {"belongs to point and spot lights"});
}

TEST(AttachedLightErrors, TheNameIsAString) {
    const std::string text = sceneText(R"("lights": [{"type": "point", "attachedTo": 3}],
      "objects": [{"name": "x", "mesh": "sphere", "material": {"rd": 1}}])");
    expectError(text, at(text, "3}"), "lights[0].attachedTo", {"expected"});
}

} // namespace
} // namespace shadelab::scene
