// SPDX-License-Identifier: MIT
// Scene::applyPresets: every material takes its model's preset, and Ia follows the preset only
// where every object's model asks for the same one (a scene switched to Strauss).

#include <gtest/gtest.h>

#include "lighting/Registry.h"
#include "scene/SceneEdits.h"
#include "scene/SceneLoader.h"

namespace shadelab::scene {
namespace {

TEST(ScenePresets, StraussEverywhereTakesItsAmbientAndOthersGiveItBack) {
    Scene scene = loadBuiltinScene("four-spheres");
    const glm::vec3 fileAmbient = scene.lights.ambient();
    ASSERT_EQ(fileAmbient, glm::vec3(1.0f));
    scene.overrideModel(*lighting::findModel("strauss"));
    scene.applyPresets(fileAmbient);
    EXPECT_EQ(scene.lights.ambient(), glm::vec3(0.2f));
    for (const Object& object : scene.objects) {
        EXPECT_FLOAT_EQ(scene.materialOf(object).smoothness, 0.8f) << object.name;
    }
    scene.overrideModel(*lighting::findModel("phong"));
    scene.applyPresets(fileAmbient);
    EXPECT_EQ(scene.lights.ambient(), fileAmbient) << "back to the file's Ia";
}

TEST(ScenePresets, MixedModelsKeepTheFilesAmbient) {
    Scene scene = loadBuiltinScene("four-spheres");
    scene.overrideModel(*lighting::findModel("strauss"));
    scene::ownSurface(scene, 0).params.model = *lighting::findModel("ashikhmin-shirley");
    scene.applyPresets(glm::vec3(0.7f));
    EXPECT_EQ(scene.lights.ambient(), glm::vec3(0.7f));
    EXPECT_EQ(scene.materialOf(0).rs, glm::vec3(0.05f));
    EXPECT_FLOAT_EQ(scene.materialOf(1).smoothness, 0.8f);
}

TEST(ScenePresets, CompareSphereIsABuiltinScene) {
    bool listed = false;
    for (const BuiltinScene& builtin : builtinScenes()) {
        listed = listed || builtin.name == "compare-sphere";
    }
    EXPECT_TRUE(listed);
    const Scene scene = loadScene("compare-sphere");
    EXPECT_EQ(scene.name, "compare-sphere");
    ASSERT_EQ(scene.objects.size(), 1u);
}

} // namespace
} // namespace shadelab::scene
