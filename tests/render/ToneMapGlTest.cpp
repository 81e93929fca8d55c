// SPDX-License-Identifier: MIT
// --exposure and --tonemap on the GPU against lighting::toDisplay on the CPU. The constant
// model's C is rd everywhere, so the middle of the sphere must be exactly the CPU's transform
// of rd, to the one LSB that float against double rounding may cost.

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <gtest/gtest.h>

#include "GlTestEnvironment.h"
#include "lighting/Evaluate.h"
#include "lighting/Registry.h"
#include "render/Renderer.h"
#include "scene/SceneEdits.h"

namespace shadelab::testing {
namespace {

using lighting::DisplayTransform;
using lighting::ToneMap;

int expected(double rd, bool srgb, const DisplayTransform& t) {
    return static_cast<int>(std::lround(255.0 * lighting::toDisplay(glm::dvec3(rd), srgb, t).r));
}

TEST(ToneMapGl, TheMiddlePixelIsTheCpusTransformOfRd) {
    const DisplayTransform cases[] = {{0.0, ToneMap::None},     {1.0, ToneMap::None},
                                      {0.0, ToneMap::Reinhard}, {1.5, ToneMap::Reinhard},
                                      {0.0, ToneMap::Aces},     {2.0, ToneMap::Aces},
                                      {-1.0, ToneMap::Aces}};
    for (const bool srgb : {false, true}) {
        for (const DisplayTransform& t : cases) {
            scene::Scene scene = builtin("compare-sphere");
            scene.overrideModel(*lighting::findModel("constant"));
            scene::ownSurface(scene, 0).params.rd = glm::vec3(0.2f, 0.45f, 0.7f);
            scene.colorSpace = srgb ? scene::ColorSpace::Srgb : scene::ColorSpace::Linear;
            scene.display = t;
            const io::Image image = render::renderOffscreen(sharedRenderer(), scene, {64, 48});
            const io::Rgba p = image.at(32, 24);
            const int r = expected(0.2, srgb, t), g = expected(0.45, srgb, t),
                      b = expected(0.7, srgb, t);
            std::printf("[ measured ] EV %+.1f %-8s %s: GPU (%d, %d, %d), CPU (%d, %d, %d)\n",
                        t.exposureEv, std::string(lighting::toneMapName(t.toneMap)).c_str(),
                        srgb ? "srgb  " : "linear", p.r, p.g, p.b, r, g, b);
            EXPECT_LE(std::abs(p.r - r), 1);
            EXPECT_LE(std::abs(p.g - g), 1);
            EXPECT_LE(std::abs(p.b - b), 1);
        }
    }
}

TEST(ToneMapGl, NoTransformLeavesEveryPixelAsItWas) {
    scene::Scene a = builtin("four-spheres"), b = builtin("four-spheres");
    b.display = DisplayTransform{0.0, ToneMap::None};
    EXPECT_EQ(render::renderOffscreen(sharedRenderer(), a, {96, 54}).bytes(),
              render::renderOffscreen(sharedRenderer(), b, {96, 54}).bytes());
}

TEST(ToneMapGl, ReinhardKeepsAnOverexposedHighlightBelowWhite) {
    scene::Scene plain = builtin("compare-sphere"), mapped = builtin("compare-sphere");
    plain.display = {2.0, ToneMap::None};
    mapped.display = {2.0, ToneMap::Reinhard};
    const io::Image a = render::renderOffscreen(sharedRenderer(), plain, {96, 72});
    const io::Image b = render::renderOffscreen(sharedRenderer(), mapped, {96, 72});
    int clippedPlain = 0, clippedMapped = 0;
    for (int y = 0; y < 72; ++y) {
        for (int x = 0; x < 96; ++x) {
            clippedPlain += a.at(x, y).b == 255 ? 1 : 0;
            clippedMapped += b.at(x, y).b == 255 ? 1 : 0;
        }
    }
    std::printf("[ measured ] pixels with blue clipped at 255, EV +2: %d (none), %d (reinhard)\n",
                clippedPlain, clippedMapped);
    EXPECT_GT(clippedPlain, 500);
    EXPECT_EQ(clippedMapped, 0) << "x/(1+x) < 1 for every finite x";
}

} // namespace
} // namespace shadelab::testing
