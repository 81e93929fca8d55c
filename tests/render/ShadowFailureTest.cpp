// SPDX-License-Identifier: MIT
// Tests that fail on the classic shadow-map mistakes, each shown to fail on the mistake
// itself: acne on a lit floor (no bias), light leaking under a sphere resting on the floor
// (peter-panning, too much bias), and a shadow on the faces turned away from the light.

#include <algorithm>
#include <cstdio>

#include <gtest/gtest.h>

#include "GlTestEnvironment.h"
#include "ReferenceCheck.h"
#include "ShadowScenes.h"
#include "reference/ReferenceRenderer.h"
#include "scene/SceneLoader.h"

namespace shadelab::testing {
namespace {

const std::string lambert = R"({"model": "lambert", "rd": 0.7})";

// Renders `scene` with the shadow pass tuned as given, then puts the tuning back.
io::Image renderTuned(scene::Scene& scene, const render::ShadowTuning& tuning) {
    render::Renderer& renderer = sharedRenderer();
    const render::ShadowTuning before = renderer.shadowPass().tuning();
    renderer.shadowPass().setTuning(tuning);
    io::Image image = render::renderOffscreen(renderer, scene, referenceTestSize);
    renderer.shadowPass().setTuning(before);
    return image;
}

render::ShadowTuning noBias() {
    render::ShadowTuning tuning;
    for (render::ShadowBias* bias : {&tuning.directional, &tuning.spot, &tuning.point}) {
        *bias = {0.0f, 0.0f, 0.0f};
    }
    return tuning;
}

render::ShadowTuning hugeBias() {
    render::ShadowTuning tuning;
    for (render::ShadowBias* bias : {&tuning.directional, &tuning.spot, &tuning.point}) {
        *bias = {300.0f, 8.0f, 2000000.0f};
    }
    return tuning;
}

// Compared pixels (no shadow boundary near) where the reference sees the light `blocked`
// or not, that come out more than 8/255 `darker` (acne on lit pixels) or brighter (light
// leaking into a shadow) than the reference.
int wrongPixels(const io::Image& gpu, const reference::ReferenceImage& cpu, bool blocked,
                bool darker) {
    int count = 0;
    for (int y = 0; y < gpu.height(); ++y) {
        for (int x = 0; x < gpu.width(); ++x) {
            const std::size_t i = static_cast<std::size_t>(y * gpu.width() + x);
            if (!reference::isInterior(cpu, x, y) || (cpu.shadowed[i] != 0) != blocked) {
                continue;
            }
            const int brighter = gpu.at(x, y).g - cpu.image.at(x, y).g;
            count += (darker ? -brighter : brighter) > maxAllowedDifference ? 1 : 0;
        }
    }
    return count;
}

int acnePixels(const io::Image& gpu, const reference::ReferenceImage& cpu) {
    return wrongPixels(gpu, cpu, false, true);
}

int leakingPixels(const io::Image& gpu, const reference::ReferenceImage& cpu) {
    return wrongPixels(gpu, cpu, true, false);
}

// A lit floor and nothing above it: every pixel is lit, so any darkening is acne.
TEST(ShadowFailures, NoAcneOnALitFloorButAcneWithoutBias) {
    scene::Scene scene = scene::parseScene(R"({"camera": {"eye": [0, 3, 7], "target": [0, -1, 0]},
"ambient": 0.15,
"lights": [{"type": "directional", "direction": [-0.5, -1, -0.3], "castsShadows": true},
           {"type": "spot", "position": [2, 4, 1], "direction": [-0.4, -1, 0], "outerDegrees": 50,
            "innerDegrees": 40, "color": 0.5, "castsShadows": true},
           {"type": "point", "position": [-2, 2, 2], "color": 0.4, "castsShadows": true}],
"objects": [{"name": "floor", "mesh": "plane", "material": {"model": "lambert", "rd": 0.7},
             "transform": [{"translate": [0, -1, 0]}, {"scale": 6}]}]})",
                                           "floor.json", ".");
    const reference::ReferenceImage cpu = reference::renderReference(scene, referenceTestSize);
    EXPECT_EQ(acnePixels(renderTuned(scene, {}), cpu), 0);
    EXPECT_GT(acnePixels(renderTuned(scene, noBias()), cpu), 100) << "the test cannot see acne";
}

// The sun high, the sphere resting on the floor: its shadow reaches the point of contact.
TEST(ShadowFailures, NoLightLeaksUnderARestingSphereButItDoesWithTooMuchBias) {
    for (const std::string light :
         {R"({"type": "directional", "direction": [-1, -0.8, -0.3], "castsShadows": true})",
          R"({"type": "spot", "position": [1, 5, 0.5], "direction": [-0.2, -1, -0.1],
              "outerDegrees": 45, "castsShadows": true})",
          R"({"type": "point", "position": [1.5, 3, 1], "castsShadows": true})"}) {
        scene::Scene scene = scene::parseScene(
            R"({"camera": {"eye": [0, 2, 4], "target": [-1, -1, 0]}, "ambient": 0.15,
"lights": [)" + light +
                R"(],
"objects": [{"name": "floor", "mesh": "plane", "material": {"model": "lambert", "rd": 0.7},
             "transform": [{"translate": [0, -1, 0]}, {"scale": 6}]},
            {"name": "resting", "mesh": "sphere", "material": {"model": "lambert", "rd": 0.7}}]})",
            "resting.json", ".");
        const reference::ReferenceImage cpu = reference::renderReference(scene, referenceTestSize);
        EXPECT_EQ(leakingPixels(renderTuned(scene, {}), cpu), 0) << light;
        const int leaking = leakingPixels(renderTuned(scene, hugeBias()), cpu);
        std::printf("[ leaking   ] %d pixels with too much bias\n", leaking);
        EXPECT_GT(leaking, 30) << "the test cannot see light leaking: " << light;
    }
}

// No shadow on the faces turned away from the light: the sun shines from behind the sphere,
// so the camera sees the half that the sphere itself blocks, lit by a light at the camera
// (casting none) and the ambient. There the light gives nothing anyway, so every pixel must be
// the reference's, without the band: a shadow factor that reached more than the blocked
// light's own term (the ambient, the other light) would darken it.
TEST(ShadowFailures, NoShadowOnFacesTurnedAwayFromTheLight) {
    for (const char* shading : {"phong", "gouraud", "flat"}) {
        scene::Scene scene = scene::parseScene(
            R"({"camera": {"eye": [0, 0.5, 5], "target": [0, 0, 0]}, "ambient": 0.2,
"lights": [{"type": "directional", "direction": [0.2, -0.3, 1], "castsShadows": true},
           {"type": "point", "position": [1, 1, 5], "color": 0.6}],
"objects": [{"mesh": "sphere", "material": {"model": "phong", "shading": ")" +
                std::string(shading) + R"(", "rd": 0.7, "ra": 0.4}}]})",
            "back.json", ".");
        const reference::ReferenceImage cpu = reference::renderReference(scene, referenceTestSize);
        const io::Image gpu = render::renderOffscreen(sharedRenderer(), scene, referenceTestSize);
        int compared = 0, worst = 0;
        for (int y = 1; y + 1 < gpu.height(); ++y) {
            for (int x = 1; x + 1 < gpu.width(); ++x) {
                const std::size_t i = static_cast<std::size_t>(y * gpu.width() + x);
                bool inside = cpu.shadowed[i] != 0;
                for (int d = 0; d < 9; ++d) {
                    inside = inside && cpu.objectAt(x + d % 3 - 1, y + d / 3 - 1) == 0;
                }
                if (!inside) {
                    continue;
                }
                ++compared;
                const io::Rgba a = gpu.at(x, y), b = cpu.image.at(x, y);
                worst = std::max(
                    {worst, std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
            }
        }
        EXPECT_GT(compared, 400) << shading;
        EXPECT_LE(worst, 2) << shading;
    }
}

} // namespace
} // namespace shadelab::testing
