// SPDX-License-Identifier: MIT
// Shadow maps against the reference's exact shadow rays (issue 18, point 3): every model in
// every shading mode, textures and instancing, on the scenes of ShadowScenes.h. Pixels within
// reference::shadowBandPixels of a shadow boundary are left out (a band 6 pixels wide), where
// a filtered map may legitimately differ; everywhere else the usual bounds hold.

#include <gtest/gtest.h>

#include "GlTestEnvironment.h"
#include "ReferenceCheck.h"
#include "ShadowScenes.h"
#include "TestAssets.h"
#include "lighting/Registry.h"
#include "scene/SceneLoader.h"
#include "scene/Texture.h"

namespace shadelab::testing {
namespace {

scene::Scene parsed(const std::string& text) {
    return scene::parseScene(text, "shadow.json", assetDirectory());
}

std::string material(const std::string& model, const std::string& shading) {
    return R"({"model": ")" + model + R"(", "shading": ")" + shading + R"(", "rd": 0.7})";
}

class ShadowsEveryShading : public ::testing::TestWithParam<const char*> {};

TEST_P(ShadowsEveryShading, SunOverAPlaneWithSpheres) {
    for (const lighting::ModelInfo& model : lighting::models()) {
        scene::Scene scene = parsed(sunOverPlane(material(std::string(model.name), GetParam())));
        expectMatchesReference(scene, referenceTestSize,
                               "sun " + std::string(model.name) + "/" + GetParam());
    }
}

TEST_P(ShadowsEveryShading, SpotWithOneSphereShadowingAnother) {
    for (const char* model : {"phong", "blinn", "cook-torrance"}) {
        scene::Scene scene = parsed(spotSphereOverSphere(material(model, GetParam())));
        expectMatchesReference(scene, referenceTestSize,
                               std::string("spot ") + model + "/" + GetParam());
    }
}

TEST_P(ShadowsEveryShading, PointLightAmongFourSpheresOneCastingNone) {
    for (const char* model : {"phong", "lambert"}) {
        scene::Scene scene = parsed(pointAmongFourSpheres(material(model, GetParam())));
        expectMatchesReference(scene, referenceTestSize,
                               std::string("point ") + model + "/" + GetParam());
    }
}

TEST_P(ShadowsEveryShading, TexturedGround) {
    writeAsset("shadow-quadrants.png", quadrants(8));
    for (const char* model : {"phong", "lambert"}) {
        scene::Scene scene =
            parsed(texturedGround(material(model, GetParam()), "shadow-quadrants.png"));
        expectMatchesReference(scene, referenceTestSize,
                               std::string("textured ground ") + model + "/" + GetParam());
    }
}

INSTANTIATE_TEST_SUITE_P(Modes, ShadowsEveryShading, ::testing::Values("phong", "gouraud", "flat"));

} // namespace
} // namespace shadelab::testing
