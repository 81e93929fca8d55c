// SPDX-License-Identifier: MIT
// The reference's term views (docs/lighting.md, "Term views") sum to its full picture: on
// scenes that never clip, so that the clamp is not in the way, ambient + diffuse + specular +
// emissive equals `all` in every pixel, every model and every shading mode, with and without
// shadows. Each picture is quantised as round(255 c), so the four parts' sum may be off by
// 4 x 0.5 and the full picture by 0.5 more: at most 2 steps, the bound below.

#include <algorithm>
#include <cstdlib>

#include <gtest/gtest.h>

#include "ShadowScenes.h"
#include "lighting/Registry.h"
#include "lighting/Terms.h"
#include "reference/ReferenceRenderer.h"
#include "scene/SceneEdits.h"
#include "scene/SceneLoader.h"

namespace shadelab::testing {
namespace {

using lighting::Term;

constexpr scene::ImageSize sumTestSize{96, 72};
constexpr int maxQuantisationError = 2;
constexpr Term parts[] = {Term::Ambient, Term::Diffuse, Term::Specular, Term::Emissive};

void expectPartsSumToAll(scene::Scene& scene, const std::string& label) {
    scene.term = Term::All;
    const reference::ReferenceImage all = reference::renderReference(scene, sumTestSize);
    std::vector<io::Image> views;
    for (const Term t : parts) {
        scene.term = t;
        views.push_back(reference::renderReference(scene, sumTestSize).image);
    }
    int worst = 0, brightest = 0, objectPixels = 0;
    for (int y = 0; y < sumTestSize.height; ++y) {
        for (int x = 0; x < sumTestSize.width; ++x) {
            if (all.objectAt(x, y) < 0) {
                continue; // the background is no part of C
            }
            ++objectPixels;
            const io::Rgba full = all.image.at(x, y);
            int sum[3] = {0, 0, 0};
            for (const io::Image& view : views) {
                const io::Rgba p = view.at(x, y);
                sum[0] += p.r;
                sum[1] += p.g;
                sum[2] += p.b;
            }
            const int channels[3] = {full.r, full.g, full.b};
            for (int c = 0; c < 3; ++c) {
                worst = std::max(worst, std::abs(sum[c] - channels[c]));
                brightest = std::max(brightest, channels[c]);
            }
        }
    }
    EXPECT_GT(objectPixels, 500) << label;
    EXPECT_LT(brightest, 255) << label << ": the scene clips, so the sum cannot be compared";
    EXPECT_LE(worst, maxQuantisationError) << label;
}

// The lecture's four spheres, the light dimmed to 0.3 so that no model's highlight clips.
const char* dimFourSpheres = R"({
  "background": [0, 0, 0], "colorSpace": "linear", "ambient": 1,
  "camera": {"eye": [0, 8, 0], "target": [0, 0, 0], "up": [0, 0, -1], "fovY": 60},
  "lights": [{"type": "point", "position": [0, 0, 0], "color": 0.3}],
  "materials": {"dim": {"model": "phong"}},
  "objects": [
    {"mesh": "sphere", "material": "dim", "transform": [{"translate": [2, 0, 0]}]},
    {"mesh": "sphere", "material": "dim", "transform": [{"translate": [-2, 0, 0]}]},
    {"mesh": "sphere", "material": "dim", "transform": [{"translate": [0, 0, 2]}]},
    {"mesh": "sphere", "material": "dim", "transform": [{"translate": [0, 0, -2]}]}
  ]
})";
// Four spheres with the lecture's light, dimmed so that no model's highlight clips.
TEST(TermSum, FourSpheresEveryModelAndMode) {
    for (const lighting::ModelInfo& model : lighting::models()) {
        for (const lighting::Shading shading : lighting::allShadings) {
            scene::Scene scene = scene::parseScene(dimFourSpheres, "terms.json", ".");
            scene.overrideModel(*lighting::findModel(model.name));
            scene.overrideShading(shading);
            scene.materials.changeEach([](lighting::Material& m) {
                m.rd = glm::vec3(0.2f, 0.3f, 0.4f);
                m.rs = glm::vec3(0.3f);
                m.ra = glm::vec3(0.1f);
            });
            scene::ownSurface(scene, 3).params.emissive = glm::vec3(0.05f, 0.1f, 0.0f);
            expectPartsSumToAll(scene, std::string(model.name) + "/" +
                                           std::string(lighting::shadingName(shading)));
        }
    }
}

// The point light among four spheres over a floor, casting shadows (ShadowScenes.h).
TEST(TermSum, ShadowsEveryMode) {
    for (const char* shading : {"phong", "gouraud", "flat"}) {
        const std::string material = R"({"model": "blinn", "shading": ")" + std::string(shading) +
                                     R"(", "rd": 0.35, "rs": 0.25, "ra": 0.5})";
        scene::Scene scene = scene::parseScene(pointAmongFourSpheres(material), "terms.json", ".");
        expectPartsSumToAll(scene, std::string("shadowed ") + shading);
    }
}

} // namespace
} // namespace shadelab::testing
