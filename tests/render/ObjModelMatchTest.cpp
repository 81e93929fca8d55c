// SPDX-License-Identifier: MIT
// OBJ models with their own materials (scripts/make-obj-models.py) drawn by the GPU against
// the CPU reference within the usual targets (ReferenceCheck.h): the 2-material panel head-on
// and turned, and the built-in crate, each texture magnified (reference/TextureSampling.h). And the
// check that the materials are really there: in the reference's picture the panel's left half is
// the paint's red, its right half the checker's two colours, and each half is its own object.

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "GlTestEnvironment.h"
#include "ReferenceCheck.h"
#include "reference/ReferenceRenderer.h"
#include "scene/SceneLoader.h"

namespace shadelab {
namespace {

using testing::expectMatchesReference;

scene::Scene modelScene(const std::string& mesh, const std::string& transform) {
    return scene::parseScene(R"({
      "camera": {"eye": [0, 0, 2.6], "target": [0, 0, 0], "fovY": 45},
      "ambient": 0.3,
      "lights": [{"type": "point", "position": [0.5, 1, 3]}],
      "objects": [{"name": "model", "mesh": )" +
                                 mesh + R"(, "transform": )" + transform + R"(}]
    })",
                             "model.json", SHADELAB_OBJ_MODELS_DIR);
}

TEST(ObjModelMatch, TwoMaterialsAndTheCrateMatchTheReference) {
    scene::Scene headOn = modelScene(R"({"file": "two-materials.obj"})", "[]");
    expectMatchesReference(headOn, {128, 128}, "model-two-materials");
    scene::Scene turned = modelScene(R"({"file": "two-materials.obj"})",
                                     R"([{"rotate": {"axis": [0, 1, 0], "degrees": 35}}])");
    expectMatchesReference(turned, {128, 128}, "model-two-materials-turned");
    scene::Scene crate = modelScene(R"({"file": "builtin:models/crate.obj"})",
                                    R"([{"rotate": {"axis": [1, 0, 0], "degrees": 25}},
                                        {"rotate": {"axis": [0, 1, 0], "degrees": 35}},
                                        {"scale": 0.75}])");
    expectMatchesReference(crate, {192, 192}, "model-crate");
}

TEST(ObjModelMatch, EachHalfHasItsMaterialAndIsItsOwnObject) {
    const scene::Scene scene = modelScene(R"({"file": "two-materials.obj"})", "[]");
    const reference::ReferenceImage picture = reference::renderReference(scene, {128, 128});
    int paint = 0, light = 0, dark = 0;
    for (int y = 24; y < 104; ++y) {
        for (int x = 24; x < 104; ++x) {
            if (x > 60 && x < 68) {
                continue; // the border between the halves
            }
            const int object = picture.objectAt(x, y);
            ASSERT_EQ(object, x < 64 ? 1 : 2) << "pixel " << x << ", " << y;
            const io::Rgba p = picture.image.at(x, y);
            if (x < 64) {
                paint += p.r > 2 * p.g && p.r > 2 * p.b;
            } else {
                light += p.r > 150 && p.g > 140;
                dark += p.b > p.r + 20;
            }
        }
    }
    EXPECT_GT(paint, 2600) << "the left half is the paint's red";
    // 2880 pixels of the right half are counted; untextured, neither count would pass 0.
    EXPECT_GT(light, 600) << "the right half has the checker's light squares";
    EXPECT_GT(dark, 600) << "and its dark blue ones";
}

} // namespace
} // namespace shadelab
