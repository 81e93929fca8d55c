// SPDX-License-Identifier: MIT
// Model files on the GPU (docs/model-files.md) against the CPU reference of the built-in model
// they write out (ReferenceCheck.h's bounds): Lambert as a BRDF (rho / pi, lit as pi f (N.L)+),
// and Phong and Blinn as the lecture's lighting() functions, in every shading mode, with
// point, spot and directional lights, a texture and shadows. The reference draws the
// material's built-in model; the GPU draws the file.

#include <gtest/gtest.h>

#include "GlTestEnvironment.h"
#include "ReferenceCheck.h"
#include "TestAssets.h"
#include "lighting/ModelFile.h"
#include "lighting/Registry.h"
#include "reference/ReferenceRenderer.h"
#include "render/Renderer.h"
#include "scene/SceneLoader.h"
#include "scene/Texture.h"

namespace shadelab {
namespace {

using testing::expectMatchesReference;

std::shared_ptr<const lighting::ModelFile> sample(const std::string& name) {
    return lighting::loadModelFile(std::string(SHADELAB_MODEL_FILE_DIR) + "/" + name, name);
}

// The built-in `model` in `shading`, then every material drawn with `file` instead, keeping
// the values of the parameters the two share (Scene::overrideModelFile).
scene::Scene sceneWith(const std::string& model, const char* shading, bool textured, bool shadows,
                       const std::string& file) {
    const std::string texture =
        textured ? R"(, "texture": {"file": "model-file-checker.png"})" : "";
    const std::string material = R"({"model": ")" + model + R"(", "shading": ")" + shading +
                                 R"(", "rs": [0.9, 0.8, 0.7], "h": 24)" + texture + "}";
    const std::string casts = shadows ? R"(, "castsShadows": true)" : "";
    // The floor only untextured: seen at a grazing angle its texels are minified, which the
    // reference's base-level lookup does not follow (tests/render/TextureMatchTest.cpp).
    const std::string floor = textured ? ""
                                       : R"(, {"mesh": "plane", "material": )" + material +
                                             R"(, "transform": [{"scale": 4}]})";
    scene::Scene s = scene::parseScene(R"({
      "camera": {"eye": [0, 1.2, 5], "target": [0, 0.6, 0]},
      "ambient": 0.25,
      "lights": [{"type": "point", "position": [3, 4, 4], "attenuation": [1, 0.02, 0.01])" +
                                           casts + R"(},
                 {"type": "spot", "position": [-2, 3, 2], "direction": [1, -1.2, -1],
                  "innerDegrees": 10, "outerDegrees": 30, "color": [0.6, 0.5, 0.4]},
                 {"type": "directional", "direction": [0.3, -1, -0.4], "color": 0.3}],
      "objects": [
        {"mesh": "sphere", "material": )" + material +
                                           R"(, "transform": [{"translate": [-1.1, 0.9, 0]}]},
        {"mesh": "cube", "material": )" + material +
                                           R"(,
         "transform": [{"translate": [1.2, 0.7, 0]}, {"rotate": {"axis": [0, 1, 0], "degrees": 35}},
                       {"scale": 0.8}]})" + floor +
                                           R"(]
    })",
                                       "model-file", testing::assetDirectory());
    if (!file.empty()) {
        s.overrideModelFile(sample(file));
    }
    return s;
}

// A checker of 6 x 3 squares, 2 texels each: every texel covers several pixels, so the GPU
// magnifies it, as the reference's base-level lookup requires (TextureMatchTest.cpp).
class WithChecker : public ::testing::Environment {
public:
    void SetUp() override {
        scene::CheckerDesc desc;
        desc.squares = {6, 3};
        desc.colors = {glm::vec3(1.0f, 0.9f, 0.2f), glm::vec3(0.2f, 0.3f, 1.0f)};
        desc.texelsPerSquare = 2;
        testing::writeAsset("model-file-checker.png", scene::makeChecker(desc)->image);
    }
};
const auto* const checkerFile = ::testing::AddGlobalTestEnvironment(new WithChecker);

struct Case {
    const char* model; // the built-in the file writes out
    const char* file;
};
const Case cases[] = {
    {"lambert", "lambert.brdf"}, {"phong", "phong.brdf"}, {"blinn", "blinn.brdf"}};

class ModelFileEveryShading : public ::testing::TestWithParam<const char*> {};

TEST_P(ModelFileEveryShading, MatchesTheBuiltInsReference) {
    for (const Case& c : cases) {
        for (const bool textured : {false, true}) {
            scene::Scene s = sceneWith(c.model, GetParam(), textured, false, c.file);
            ASSERT_TRUE(s.materialOf(0).file);
            expectMatchesReference(
                s, {160, 120}, std::string(c.file) + (textured ? " textured/" : "/") + GetParam());
        }
    }
}

// With shadows the file draws exactly what the built-in draws (the shadow terms are the
// engine's, around the model's c(L)); the built-in's own shadows are held to the reference by
// ShadowMatchTest.
TEST_P(ModelFileEveryShading, ShadowsAreTheBuiltInsExactly) {
    scene::Scene file = sceneWith("phong", GetParam(), false, true, "phong.brdf");
    scene::Scene builtin = sceneWith("phong", GetParam(), false, true, "");
    const io::Image a = render::renderOffscreen(testing::sharedRenderer(), file, {160, 120});
    const io::Image b = render::renderOffscreen(testing::sharedRenderer(), builtin, {160, 120});
    EXPECT_TRUE(a.bytes() == b.bytes());
}

INSTANTIATE_TEST_SUITE_P(Modes, ModelFileEveryShading,
                         ::testing::Values("flat", "gouraud", "phong"));

// The test can fail: a file whose Phong lacks the highlight is told apart from the built-in.
TEST(ModelFileMatch, ADifferentModelDoesNotMatch) {
    scene::Scene s = sceneWith("phong", "phong", false, false, "lambert.brdf");
    const io::Image gpu = render::renderOffscreen(testing::sharedRenderer(), s, {160, 120});
    const reference::Comparison check =
        reference::compareInterior(gpu, reference::renderReference(s, {160, 120}), 2);
    EXPECT_GT(check.maxDifference, testing::maxAllowedDifference) << check.summary();
}

} // namespace
} // namespace shadelab
