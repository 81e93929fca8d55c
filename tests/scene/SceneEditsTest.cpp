// SPDX-License-Identifier: MIT
// The viewer's scene edits without a window: planting stands a tree on the point, deleting
// takes the subtree and keeps parents and attached lights pointing at the right objects.

#include <gtest/gtest.h>

#include "scene/SceneEdits.h"
#include "scene/SceneLoader.h"

namespace shadelab::scene {
namespace {

Scene tree() {
    return parseScene(R"({"camera": {"eye": [0, 0, 5], "target": [0, 0, 0]},
      "lights": [{"type": "point", "attachedTo": "b1"}, {"type": "point", "attachedTo": "c"}],
      "materials": {"plant": {"model": "blinn", "rd": [0.1, 0.2, 0.3]}},
      "objects": [
        {"name": "a", "mesh": "cube", "material": {"rd": 1}},
        {"name": "b", "transform": [{"translate": [1, 0, 0]}], "children": [
          {"name": "b1", "mesh": "cube", "material": {"rd": 1}, "transform": [{"translate": [0, 2, 0]}],
           "children": [{"name": "b11", "mesh": "cube", "material": {"rd": 1}}]},
          {"name": "b2", "mesh": "cube", "material": {"rd": 1}}]},
        {"name": "c", "mesh": "sphere", "material": {"rd": 1}, "children": [
          {"name": "c1", "mesh": "cube", "material": {"rd": 1}}]}]})",
                      "t.json", ".");
}

TEST(SceneEdits, SubtreesAreContiguous) {
    const Scene scene = tree();
    EXPECT_EQ(subtreeSize(scene, 0), 1u);
    EXPECT_EQ(subtreeSize(scene, 1), 4u);
    EXPECT_EQ(subtreeSize(scene, 2), 2u);
    EXPECT_EQ(subtreeSize(scene, 5), 2u);
}

TEST(SceneEdits, DeletingAGroupTakesItsChildrenAndRenumbersTheRest) {
    Scene scene = tree();
    const glm::vec3 carried = scene.lights.lights()[0].position;
    EXPECT_EQ(carried, glm::vec3(1, 2, 0));
    removeObject(scene, 1);
    ASSERT_EQ(scene.objects.size(), 3u);
    EXPECT_EQ(scene.objects[1].name, "c");
    EXPECT_EQ(scene.objects[2].name, "c1");
    EXPECT_EQ(scene.objects[2].parent, 1);
    EXPECT_EQ(scene.lights.lights()[0].attachedTo, -1) << "its carrier is gone";
    EXPECT_EQ(scene.lights.lights()[0].position, carried) << "it stays where it was";
    EXPECT_EQ(scene.lights.lights()[1].attachedTo, 1);
    // The world matrices still work: every parent comes before its child.
    EXPECT_EQ(scene.worldMatrices(0.0).size(), 3u);
}

TEST(SceneEdits, APlantStandsUprightOnThePointAtASeededSize) {
    Scene scene = tree();
    const std::size_t index = plantAt(scene, {3, 0.5f, -2}, 7);
    ASSERT_EQ(index, 7u);
    const Object& plant = scene.objects[index];
    EXPECT_EQ(plant.name, "planted-1");
    EXPECT_EQ(plant.parent, -1);
    EXPECT_EQ(scene.materialOf(plant).rd, glm::vec3(0.1f, 0.2f, 0.3f))
        << "the scene's plant material";
    const glm::mat4 m = scene.worldMatrices(0.0)[index];
    // The base of the trunk (0, -1, 0) lands on the point, and the trunk's axis stays +y.
    const glm::vec3 base(m * glm::vec4(0, -1, 0, 1));
    EXPECT_NEAR(base.x, 3.0f, 1e-5f);
    EXPECT_NEAR(base.y, 0.5f, 1e-5f);
    EXPECT_NEAR(base.z, -2.0f, 1e-5f);
    const glm::vec3 up(m * glm::vec4(0, 1, 0, 0));
    EXPECT_NEAR(up.x, 0.0f, 1e-5f);
    EXPECT_NEAR(up.z, 0.0f, 1e-5f);
    EXPECT_GE(up.y, 0.8f);
    EXPECT_LE(up.y, 1.6f);
    // The same seed plants the same tree; another seed another one; names stay unique.
    Scene again = tree();
    plantAt(again, {3, 0.5f, -2}, 7);
    EXPECT_EQ(again.worldMatrices(0.0)[index], m);
    EXPECT_EQ(again.objects[index].meshLabel, plant.meshLabel);
    // A copy: planting again grows the object list, which may move `plant`.
    const std::string firstLabel = plant.meshLabel;
    const std::size_t second = plantAt(scene, {0, 0, 0}, 8);
    EXPECT_EQ(scene.objects[second].name, "planted-2");
    EXPECT_NE(scene.objects[second].meshLabel, firstLabel);
}

} // namespace
} // namespace shadelab::scene
