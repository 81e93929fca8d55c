// SPDX-License-Identifier: MIT
// The viewer's L, K and N keys in a real window (Xvfb): L switches the camera's flashlight off
// and on; K pins the sky to a cube around the origin, so that moving the camera shows it; N
// switches the materials' maps off and on.

#include <cstdlib>

#include <gtest/gtest.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "ViewerTestSupport.h"

namespace shadelab {
namespace {

using testing::openViewer;
using viewer::InputEvent;
using viewer::InputKind;

void press(viewer::Viewer& viewer, int code) {
    viewer.handle({.kind = InputKind::Key, .key = code, .pressed = true});
    viewer.handle({.kind = InputKind::Key, .key = code, .pressed = false});
}

TEST(ViewerKeys, LSwitchesTheFlashlightOffAndOn) {
    auto viewer = openViewer("lights");
    const io::Image on = viewer->captureFrame();
    press(*viewer, GLFW_KEY_L);
    const io::Image off = viewer->captureFrame();
    const auto flashlight = [&] {
        for (const scene::Light& light : viewer->scene().lights.lights()) {
            if (light.type == scene::LightType::Flashlight) {
                return light;
            }
        }
        ADD_FAILURE() << "the lights scene has a flashlight";
        return scene::Light();
    };
    EXPECT_FALSE(flashlight().enabled);
    EXPECT_GT(testing::countDifferent(on, off, 8), 50u) << "the flashlight's disc went dark";
    press(*viewer, GLFW_KEY_L);
    EXPECT_TRUE(flashlight().enabled);
    EXPECT_EQ(testing::countDifferent(on, viewer->captureFrame(), 1), 0u);
}

TEST(ViewerKeys, LAddsAFlashlightWhereThereIsNone) {
    auto viewer = openViewer("four-spheres");
    const std::size_t before = viewer->scene().lights.lights().size();
    press(*viewer, GLFW_KEY_L);
    ASSERT_EQ(viewer->scene().lights.lights().size(), before + 1);
    const scene::Light& added = viewer->scene().lights.lights().back();
    EXPECT_EQ(added.type, scene::LightType::Flashlight);
    EXPECT_EQ(added.position, viewer->scene().camera.desc().eye) << "it sits at the eye";
}

// The sky at infinity ignores where the camera is; pinned (K), it is a box of finite size,
// so the same turn from another place shows another part of it.
TEST(ViewerKeys, KPinsTheSkyToABox) {
    auto viewer = openViewer("textures");
    const io::Image free = viewer->captureFrame();
    press(*viewer, GLFW_KEY_K);
    EXPECT_TRUE(viewer->renderer().skyAnchor().anchored);
    const io::Image pinned = viewer->captureFrame();
    // The top rows show only sky (the scene's earth spins, so the rest changes with time);
    // pinned, the eye is off the box's centre, so they change.
    const auto changedSkyPixels = [](const io::Image& a, const io::Image& b) {
        std::size_t changed = 0;
        for (int y = 0; y < 8; ++y) {
            for (int x = 0; x < a.width(); ++x) {
                const io::Rgba p = a.at(x, y), q = b.at(x, y);
                changed += (std::abs(p.r - q.r) + std::abs(p.g - q.g) + std::abs(p.b - q.b)) > 3;
            }
        }
        return changed;
    };
    EXPECT_GT(changedSkyPixels(free, pinned), 20u);
    press(*viewer, GLFW_KEY_K);
    EXPECT_EQ(changedSkyPixels(free, viewer->captureFrame()), 0u);
}

// N: the materials scene without its maps (the bricks' bevels, the lamp's glowing checker)
// and with them again, as it was.
TEST(ViewerKeys, NSwitchesTheMapsOffAndOn) {
    auto viewer = openViewer("materials");
    const io::Image on = viewer->captureFrame();
    press(*viewer, GLFW_KEY_N);
    EXPECT_FALSE(viewer->renderer().options().surfaceMaps);
    EXPECT_GT(testing::countDifferent(on, viewer->captureFrame(), 8), 200u);
    press(*viewer, GLFW_KEY_N);
    EXPECT_TRUE(viewer->renderer().options().surfaceMaps);
    EXPECT_EQ(testing::countDifferent(on, viewer->captureFrame(), 1), 0u);
}

} // namespace
} // namespace shadelab
