// SPDX-License-Identifier: MIT
// The viewer gizmo's Placement (scene/Placement.h): its matrix around an object's transform
// steps, a pivot moved without changing it, and Ctrl+S writing it as ordinary steps that read
// back as the same matrix; and a saved scene with children (solar-system) keeps its shape.

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "scene/SceneLoader.h"
#include "scene/SceneWriter.h"

namespace shadelab::scene {
namespace {

void expectNear(const glm::mat4& a, const glm::mat4& b, float tolerance) {
    for (int c = 0; c < 4; ++c) {
        for (int r = 0; r < 4; ++r) {
            EXPECT_NEAR(a[c][r], b[c][r], tolerance) << "column " << c << ", row " << r;
        }
    }
}

Placement aTurnAMoveAndAScale() {
    Placement p;
    p.pivot = {2.0f, 0.0f, 0.0f};
    p.offset = {0.5f, -0.25f, 1.0f};
    p.rotation = glm::angleAxis(glm::radians(-90.0f), glm::vec3(0.0f, 1.0f, 0.0f));
    p.scale = {1.5f, 1.0f, 0.5f};
    return p;
}

TEST(Placement, AroundTheStepsItMovesTurnsAboutThePivotAndScalesTheMesh) {
    EXPECT_TRUE(Placement{}.isIdentity());
    Scene scene = loadBuiltinScene("four-spheres"); // east: translate [2, 0, 0]
    scene.objects[0].placement = aTurnAMoveAndAScale();
    const glm::mat4 world = scene.worldMatrices(0.0)[0];
    // The origin goes to pivot + offset; x of the mesh turns -90 degrees about y to +z, and
    // is scaled 1.5 first.
    expectNear(world,
               glm::translate(glm::mat4(1.0f), glm::vec3(2.5f, -0.25f, 1.0f)) *
                   glm::rotate(glm::mat4(1.0f), glm::radians(-90.0f), glm::vec3(0, 1, 0)) *
                   glm::scale(glm::mat4(1.0f), glm::vec3(1.5f, 1.0f, 0.5f)),
               1e-5f);
    EXPECT_NEAR(world[0].z, 1.5f, 1e-5f);
}

TEST(Placement, RepivotingKeepsTheMatrix) {
    Placement p = aTurnAMoveAndAScale();
    const glm::mat4 before = p.before();
    p.repivot({-3.0f, 1.0f, 4.0f});
    expectNear(p.before(), before, 1e-5f);
    EXPECT_EQ(p.pivot, glm::vec3(-3.0f, 1.0f, 4.0f));
}

TEST(Placement, CtrlSWritesItAsStepsThatReadBackAsTheSameMatrix) {
    Scene scene = loadBuiltinScene("four-spheres");
    scene.objects[0].placement = aTurnAMoveAndAScale();
    scene.objects[1].placement.offset = {0.0f, 0.0f, -1.25f}; // a move alone: one step
    const std::string json = sceneToJson(scene);
    const Scene back = parseScene(json, "saved.json", ".");
    const auto world = scene.worldMatrices(0.0), read = back.worldMatrices(0.0);
    ASSERT_EQ(read.size(), world.size());
    for (std::size_t i = 0; i < world.size(); ++i) {
        expectNear(read[i], world[i], 1e-5f);
    }
    const nlohmann::json west = nlohmann::json::parse(json)["objects"][1]["transform"];
    EXPECT_EQ(west, nlohmann::json::parse(R"([{"translate": [0, 0, -1.25]},
                                              {"translate": [-2, 0, 0]}])"))
        << "the move before the file's own step";
}

TEST(Placement, ASavedSceneWithChildrenKeepsItsHierarchy) {
    Scene scene = loadBuiltinScene("solar-system");
    const std::size_t last = scene.objects.size() - 1;
    ASSERT_GE(scene.objects[last].parent, 0) << "the last object is a child";
    scene.objects[last].placement.offset = {0.0f, 0.5f, 0.0f};
    const Scene back = parseScene(sceneToJson(scene), "saved.json", ".");
    ASSERT_EQ(back.objects.size(), scene.objects.size());
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        EXPECT_EQ(back.objects[i].parent, scene.objects[i].parent) << i;
        EXPECT_EQ(back.materialOf(i), scene.materialOf(i)) << i;
    }
    expectNear(back.worldMatrices(2.0)[last], scene.worldMatrices(2.0)[last], 1e-4f);
}

} // namespace
} // namespace shadelab::scene
