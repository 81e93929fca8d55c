// SPDX-License-Identifier: MIT
// Term views (docs/lighting.md, "Term views") against the CPU reference's own terms: each
// part of C alone, for every lit model in every shading mode, and with shadows, a texture,
// the sky's light and emission; with the usual bounds of ReferenceCheck.h. Each view must
// also show something (a view that draws black everywhere would match a black reference), and
// `all` compiles and draws exactly what it did before term views.

#include <algorithm>

#include <gtest/gtest.h>

#include "GlTestEnvironment.h"
#include "ReferenceCheck.h"
#include "ShadowScenes.h"
#include "TestAssets.h"
#include "lighting/Registry.h"
#include "lighting/Terms.h"
#include "render/Renderer.h"
#include "scene/SceneEdits.h"
#include "scene/SceneLoader.h"

namespace shadelab::testing {
namespace {

using lighting::Term;

// The brief's size: four spheres at 96 x 72, 12 models x modes x terms in a few seconds.
constexpr scene::ImageSize termTestSize{96, 72};

// The brightest channel over the objects' interior pixels: what the view shows.
int brightestOnObjects(const io::Image& image, const reference::ReferenceImage& ref) {
    int brightest = 0;
    for (int y = 1; y + 1 < image.height(); ++y) {
        for (int x = 1; x + 1 < image.width(); ++x) {
            if (reference::isInterior(ref, x, y)) {
                const io::Rgba p = image.at(x, y);
                brightest = std::max({brightest, int(p.r), int(p.g), int(p.b)});
            }
        }
    }
    return brightest;
}

// The view matches the reference's same view, and shows at least `atLeast` somewhere.
void expectTermMatches(scene::Scene& scene, Term term, const std::string& label, int atLeast) {
    scene.term = term;
    const std::string name = label + " " + std::string(lighting::termName(term));
    expectMatchesReference(scene, termTestSize, name);
    const reference::ReferenceImage ref = reference::renderReference(scene, termTestSize);
    const io::Image gpu = render::renderOffscreen(sharedRenderer(), scene, termTestSize);
    EXPECT_GE(brightestOnObjects(gpu, ref), atLeast) << name << ": the view shows nothing";
}

class TermViewsEveryShading : public ::testing::TestWithParam<const char*> {};

TEST_P(TermViewsEveryShading, FourSpheresEveryLitModel) {
    const lighting::Shading shading = *lighting::findShading(GetParam());
    for (const lighting::ModelInfo& model : lighting::models()) {
        if (!model.usesLights) {
            continue; // constant: ConstantIsEmissive below
        }
        scene::Scene scene = builtin("four-spheres");
        scene.overrideModel(*lighting::findModel(model.name));
        scene.overrideShading(shading);
        scene.applyPresets(scene.lights.ambient()); // each model's highlight visible
        const std::string label = "terms " + std::string(model.name) + "/" + GetParam();
        expectTermMatches(scene, Term::Ambient, label, 5);
        expectTermMatches(scene, Term::Diffuse, label, 40);
        // Lambert has no specular part: its view is black, as the reference's.
        expectTermMatches(scene, Term::Specular, label, model.name == "lambert" ? 0 : 20);
        // No emission in four-spheres: the emissive view is black, as the reference's.
        expectTermMatches(scene, Term::Emissive, label, 0);
    }
}

TEST_P(TermViewsEveryShading, ShadowsAndATexture) {
    writeAsset("term-quadrants.png", quadrants(8));
    for (const char* model : {"phong", "cook-torrance"}) {
        const std::string material = R"({"model": ")" + std::string(model) + R"(", "shading": ")" +
                                     GetParam() + R"(", "rd": 0.7, "rs": 0.6, "ra": 0.2})";
        scene::Scene scene = scene::parseScene(texturedGround(material, "term-quadrants.png"),
                                               "terms.json", assetDirectory());
        const std::string label =
            std::string("terms textured shadowed ") + model + "/" + GetParam();
        expectTermMatches(scene, Term::Ambient, label, 5);
        expectTermMatches(scene, Term::Diffuse, label, 40);
        expectTermMatches(scene, Term::Specular, label, 5);
    }
}

INSTANTIATE_TEST_SUITE_P(Modes, TermViewsEveryShading,
                         ::testing::Values("phong", "gouraud", "flat"));

// The sky's light: its diffuse lobe in the diffuse view, its specular lobe in the specular.
TEST(TermViews, EnvironmentLightSplitsIntoItsLobes) {
    scene::Scene scene = scene::parseScene(R"({
      "colorSpace": "srgb", "ambient": 0,
      "camera": {"eye": [0, 3.87, 13.76], "target": [0, 0, 0], "fovY": 11},
      "sky": {"gradient": {"zenith": [0.15, 0.35, 0.85], "horizon": [0.9, 0.85, 0.75],
                           "nadir": [0.25, 0.2, 0.15]}},
      "environmentLight": {"intensity": 1},
      "objects": [{"mesh": {"type": "sphere", "slices": 128, "stacks": 64},
                   "material": {"model": "cook-torrance", "distribution": "ggx",
                                "rd": [0.5, 0.2, 0.1], "rs": 1, "f0": 0.5, "roughness": 0.5}}]
    })",
                                           "terms-sky", "", scene::loader::AssetSource::Embedded);
    expectTermMatches(scene, Term::Diffuse, "terms sky", 40);
    expectTermMatches(scene, Term::Specular, "terms sky", 40);
    expectTermMatches(scene, Term::Ambient, "terms sky", 0);
}

// `constant` is unlit, all of it emissive; emission is the emissive view and nothing else's.
TEST(TermViews, ConstantAndEmissionAreEmissive) {
    for (const char* shading : {"phong", "gouraud", "flat"}) {
        scene::Scene scene = builtin("four-spheres");
        scene.overrideShading(*lighting::findShading(shading));
        scene::ownSurface(scene, 0).params.model = *lighting::findModel("constant");
        scene::ownSurface(scene, 1).params.emissive = glm::vec3(0.3f, 0.15f, 0.0f);
        const std::string label = std::string("terms emission ") + shading;
        expectTermMatches(scene, Term::Emissive, label, 70);
        expectTermMatches(scene, Term::Diffuse, label, 40);
    }
}

// `all` is the picture without term views, byte for byte: its programs compile as before.
TEST(TermViews, AllIsThePictureWithoutTermViews) {
    scene::Scene a = builtin("four-spheres"), b = builtin("four-spheres");
    b.term = Term::Specular;
    const io::Image specular = render::renderOffscreen(sharedRenderer(), b, termTestSize);
    b.term = Term::All;
    EXPECT_EQ(render::renderOffscreen(sharedRenderer(), a, termTestSize).bytes(),
              render::renderOffscreen(sharedRenderer(), b, termTestSize).bytes());
    EXPECT_NE(specular.bytes(), render::renderOffscreen(sharedRenderer(), a, termTestSize).bytes());
}

} // namespace
} // namespace shadelab::testing
