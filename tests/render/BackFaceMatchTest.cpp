// SPDX-License-Identifier: MIT
// The back of an open surface (docs/lighting.md, "Back faces"): seen from below, a plane is
// lit as a surface whose normal points down, in every shading mode, textured or not, and the
// GPU agrees with the CPU reference (ReferenceCheck.h).

#include <gtest/gtest.h>

#include "GlTestEnvironment.h"
#include "ReferenceCheck.h"
#include "reference/ReferenceRenderer.h"
#include "scene/SceneLoader.h"

namespace shadelab {
namespace {

using testing::expectMatchesReference;
using testing::referenceTestSize;

// A plane at y = 0 seen from below (the eye at y = -3), one point light at `lightY`. With
// `shadows`, the light casts them and a small cube between it and the plane's back throws one,
// so the shaders' per-light parts (shadows.glsl) are tested on the back side too.
scene::Scene planeFromBelow(const std::string& material, double lightY, bool shadows = false) {
    const std::string cube =
        shadows ? R"(, {"mesh": "cube", "material": {"model": "lambert", "rd": 0.5},
                       "transform": [{"scale": 0.3}, {"translate": [0.2, -0.6, 0.1]}]})"
                : "";
    return scene::parseScene(R"({
      "colorSpace": "linear", "ambient": 0.2,
      "camera": {"eye": [0, -3, 2.5], "target": [0, 0, 0], "fovY": 50},
      "lights": [{"type": "point", "position": [0.3, )" +
                                 std::to_string(lightY) + R"(, 0.2], "castsShadows": )" +
                                 (shadows ? "true" : "false") + R"(}],
      "objects": [{"mesh": "plane", "material": )" +
                                 material + R"(, "transform": [{"scale": 3}]})" + cube + R"(]
    })",
                             "plane-from-below", ".");
}

const char* const materials[] = {
    R"({"model": "lambert", "shading": "flat", "rd": 0.8, "ra": 0.5})",
    R"({"model": "lambert", "shading": "gouraud", "rd": 0.8, "ra": 0.5})",
    R"({"model": "phong", "shading": "phong", "rd": 0.7, "ra": 0.5, "rs": 0.5, "h": 20})",
    R"({"model": "blinn", "shading": "gouraud", "rd": 0.7, "rs": 0.5, "h": 20,
        "texture": {"checker": {"squares": [4, 4], "colors": [1, 0.3]}}})",
    R"({"model": "phong", "shading": "phong", "rd": 0.7, "rs": 0.5, "h": 20,
        "texture": {"checker": {"squares": [4, 4], "colors": [1, 0.3]}}})",
    R"({"model": "phong", "shading": "flat", "rd": 0.7, "rs": 0.5, "h": 20,
        "texture": {"checker": {"squares": [4, 4], "colors": [1, 0.3]}}})",
};

TEST(BackFaceMatch, ABackLitFromItsOwnSideMatchesTheReference) {
    int i = 0;
    for (const char* material : materials) {
        for (const double lightY : {2.0, -1.5}) {
            scene::Scene scene = planeFromBelow(material, lightY);
            expectMatchesReference(scene, referenceTestSize,
                                   "back-face-" + std::to_string(i) +
                                       (lightY > 0 ? "-light-above" : "-light-below"));
        }
        ++i;
    }
}

// The back side's shadow parts: every shading mode, a light below casting a cube's shadow
// onto the plane's back.
TEST(BackFaceMatch, AShadowOnTheBackMatchesTheReference) {
    int i = 0;
    for (const char* material : materials) {
        scene::Scene scene = planeFromBelow(material, -1.5, true);
        expectMatchesReference(scene, referenceTestSize, "back-face-shadow-" + std::to_string(i++));
    }
}

// The rule itself, on the reference: from below, a light above the plane leaves only the
// ambient term ra Ia = 0.1 (26 of 255 in linear output); a light below lights it.
TEST(BackFaceMatch, FromBelowOnlyALightBelowLightsThePlane) {
    const int x = referenceTestSize.width / 2, y = referenceTestSize.height / 2;
    for (const char* material : {materials[0], materials[1], materials[2]}) {
        const reference::ReferenceImage above =
            reference::renderReference(planeFromBelow(material, 2.0), referenceTestSize);
        ASSERT_EQ(above.objectAt(x, y), 0);
        EXPECT_NEAR(above.image.at(x, y).r, 26, 1) << material;
        const reference::ReferenceImage below =
            reference::renderReference(planeFromBelow(material, -1.5), referenceTestSize);
        EXPECT_GT(below.image.at(x, y).r, 80) << material;
    }
}

} // namespace
} // namespace shadelab
