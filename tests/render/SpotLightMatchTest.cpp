// SPDX-License-Identifier: MIT
// Spot lights and the flashlight against the CPU reference (ReferenceCheck.h): the soft and
// the hard edge of the cone, in every shading mode, and a flashlight that follows the camera.

#include <algorithm>
#include <cstdlib>

#include <gtest/gtest.h>

#include "GlTestEnvironment.h"
#include "ReferenceCheck.h"
#include "lighting/Registry.h"
#include "scene/SceneLoader.h"

namespace shadelab {
namespace {

using testing::expectMatchesReference;
using testing::referenceTestSize;

// A floor lit by two spots from above, the left soft (15 to 25 degrees), the right hard
// (20 = 20), and a sphere that both reach. The floor is tessellated as a sphere flattened to a
// disc would not be: it is the plane, two triangles, so Phong shading draws the cone's edge.
scene::Scene spotScene(const std::string& model, const std::string& shading) {
    const std::string material =
        R"({"model": ")" + model + R"(", "shading": ")" + shading + R"(", "h": 20})";
    return scene::parseScene(R"({
      "camera": {"eye": [0, 7, 0.001], "target": [0, 0, 0], "up": [0, 0, -1], "fovY": 50},
      "ambient": 0.2,
      "lights": [
        {"type": "spot", "position": [-1.6, 4, 0], "direction": [0, -1, 0],
         "innerDegrees": 15, "outerDegrees": 25, "color": [1, 0.9, 0.7]},
        {"type": "spot", "position": [1.6, 4, 0], "direction": [0.1, -1, 0],
         "innerDegrees": 20, "outerDegrees": 20, "color": [0.6, 0.8, 1],
         "attenuation": [1, 0, 0.02]}],
      "objects": [
        {"mesh": "plane", "material": )" +
                                 material + R"(, "transform": [{"scale": 3}]},
        {"mesh": "sphere", "material": )" +
                                 material + R"(,
         "transform": [{"translate": [0, 0.8, 1.2]}, {"scale": 0.8}]}]
    })",
                             "spots", ".");
}

class SpotEveryShading : public ::testing::TestWithParam<const char*> {};

TEST_P(SpotEveryShading, SoftAndHardEdgesMatchTheReference) {
    for (const char* model : {"lambert", "phong", "cook-torrance"}) {
        scene::Scene scene = spotScene(model, GetParam());
        expectMatchesReference(scene, referenceTestSize,
                               std::string("spots ") + model + "/" + GetParam());
    }
}

INSTANTIATE_TEST_SUITE_P(Modes, SpotEveryShading, ::testing::Values("phong", "gouraud", "flat"));

// The hard edge is a step and the soft one a ramp, on the row through both spots' centres
// (z = 0; the camera looks straight down, 256 pixels for 6.5 units, 39 pixels a unit). The
// right spot (hard, 20 degrees, pointing a little to +x) lights x = 0.6 to 3.5 in blue; the
// left one (15 to 25 degrees, from x = -1.6) ramps over 0.8 units on each side, and ends at
// x = 0.27, column 138.
TEST(SpotEdges, TheHardEdgeIsAStepAndTheSoftOneARamp) {
    scene::Scene scene = spotScene("lambert", "phong");
    const io::Image gpu = render::renderOffscreen(testing::sharedRenderer(), scene, {256, 256});
    // The largest change between neighbouring floor pixels (the background beyond the plane's
    // edge reads 0 and is skipped), and the range of values, in one channel.
    struct Profile {
        int largestJump = 0, lowest = 255, highest = 0;
    };
    const auto profile = [&gpu](int from, int to, int channel) {
        Profile p;
        for (int x = from; x < to; ++x) {
            const io::Rgba a = gpu.at(x, 128), b = gpu.at(x + 1, 128);
            const int va = channel == 0 ? a.r : a.b, vb = channel == 0 ? b.r : b.b;
            if (va == 0 || vb == 0) {
                continue;
            }
            p.largestJump = std::max(p.largestJump, std::abs(va - vb));
            p.lowest = std::min(p.lowest, va);
            p.highest = std::max(p.highest, va);
        }
        return p;
    };
    const Profile hard = profile(142, 255, 2);
    EXPECT_GT(hard.largestJump, 100) << "the hard edge should be a step from ambient to lit";
    const Profile soft = profile(0, 127, 0);
    EXPECT_LE(soft.largestJump, 4) << "the soft edge should ramp, with no step";
    EXPECT_GT(soft.highest - soft.lowest, 50) << "the soft edge should ramp down from the centre";
}

// The flashlight sits at the eye and points at the target: after the camera moves, it moves
// with it (through the Observer), and both pictures match the reference, which places the
// flashlight from the camera itself.
TEST(Flashlight, FollowsACameraMove) {
    scene::Scene scene = scene::parseScene(R"({
      "camera": {"eye": [0, 3, 6], "target": [0, 0, 0]},
      "ambient": 0.1,
      "lights": [{"type": "flashlight", "innerDegrees": 8, "outerDegrees": 12,
                  "attenuation": [1, 0, 0.01]}],
      "objects": [
        {"mesh": "plane", "material": {"model": "phong", "h": 10}, "transform": [{"scale": 5}]},
        {"mesh": "sphere", "material": {"model": "blinn", "h": 30},
         "transform": [{"translate": [1.5, 0.7, 0]}, {"scale": 0.7}]}]
    })",
                                           "flashlight", ".");
    const testing::ReferenceCheck first =
        expectMatchesReference(scene, referenceTestSize, "flashlight before the move");
    const io::Image before =
        render::renderOffscreen(testing::sharedRenderer(), scene, referenceTestSize);
    scene.camera.lookAt({4, 2, 3}, {1.5, 0.7, 0});
    ASSERT_EQ(scene.lights.lights()[0].position, glm::vec3(4, 2, 3))
        << "the flashlight did not follow the camera";
    expectMatchesReference(scene, referenceTestSize, "flashlight after the move");
    const io::Image after =
        render::renderOffscreen(testing::sharedRenderer(), scene, referenceTestSize);
    EXPECT_NE(before.bytes(), after.bytes());
    EXPECT_GT(first.objects.interiorPixels, 0u);
}

// Switched off (the viewer's L key), a light contributes nothing on either side.
TEST(Flashlight, SwitchedOffLightsNothing) {
    scene::Scene scene = scene::parseScene(R"({
      "camera": {"eye": [0, 3, 6], "target": [0, 0, 0]},
      "ambient": 0.3,
      "lights": [{"type": "flashlight"}],
      "objects": [{"mesh": "plane", "material": {"model": "lambert"},
                   "transform": [{"scale": 5}]}]
    })",
                                           "flashlight-off", ".");
    scene::Light light = scene.lights.lights()[0];
    light.enabled = false;
    scene.lights.set(0, light);
    const testing::ReferenceCheck check =
        expectMatchesReference(scene, referenceTestSize, "flashlight off");
    const io::Image gpu =
        render::renderOffscreen(testing::sharedRenderer(), scene, referenceTestSize);
    // Ambient only: 0.3 * 0.1 = 0.03 everywhere on the floor.
    EXPECT_EQ(gpu.at(64, 60).r, 8);
    EXPECT_GT(check.objects.interiorPixels, 0u);
}

} // namespace
} // namespace shadelab

namespace shadelab {
namespace {

// The built-in `lights` scene: every light type and the flashlight at once, in each mode.
TEST(BuiltinLightsScene, MatchesTheReferenceInEveryMode) {
    for (lighting::Shading shading : lighting::allShadings) {
        scene::Scene scene = testing::builtin("lights");
        scene.overrideShading(shading);
        expectMatchesReference(scene, referenceTestSize,
                               "lights scene " + std::string(lighting::shadingName(shading)));
    }
}

} // namespace
} // namespace shadelab
