// SPDX-License-Identifier: MIT
// The viewer's mouse (docs/viewer.md, Mouse) in a real window: replayed clicks select the
// object under the cursor, a drag selects nothing, a right click plants a tree where the
// cursor points (found again by picking), Delete removes it, and Tab into the forest and back
// keeps drawing what `shadelab render` draws, with time going on.

#include <cmath>

#include <gtest/gtest.h>

#include <glm/trigonometric.hpp>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "ViewerTestSupport.h"
#include "render/PickPass.h"
#include "scene/SceneLoader.h"

namespace shadelab {
namespace {

using testing::frames;
using testing::openViewer;
using viewer::InputEvent;
using viewer::InputKind;

// Four-spheres from above in the 256 x 192 window: at the spheres' tops (7 below the eye) one
// unit is 192 / (2 * 7 * tan 30) = 23.75 pixels, so east's top is at (175.5, 96) and west's
// at (80.5, 96); the corner sees the background.
TEST(ViewerGl, AReplayedClickSelectsTheObjectUnderTheCursor) {
    const std::filesystem::path dir = testing::scratchDirectory("clicks");
    testing::writeText(dir / "clicks.txt", "2 click 175 96\n"
                                           "4 click 80 96 left\n"
                                           "6 click 3 3\n"
                                           "8 mouse move 175 96\n"
                                           "9 mouse down left\n"
                                           "10 mouse move 190 96\n"
                                           "11 mouse up left\n");
    viewer::ViewerOptions options;
    options.input = dir / "clicks.txt";
    auto viewer = openViewer("four-spheres", std::move(options));
    frames(*viewer, 3);
    EXPECT_EQ(viewer->interaction().selected(), 0) << "east";
    frames(*viewer, 2);
    EXPECT_EQ(viewer->interaction().selected(), 1) << "west";
    frames(*viewer, 2);
    EXPECT_EQ(viewer->interaction().selected(), -1) << "the background selects nothing";
    viewer->handle({.kind = InputKind::CursorMove, .x = 175, .y = 96});
    viewer->handle({.kind = InputKind::MouseButton, .button = 0, .pressed = true});
    viewer->handle({.kind = InputKind::MouseButton, .button = 0, .pressed = false});
    EXPECT_EQ(viewer->interaction().selected(), 0);
    frames(*viewer, 6);
    EXPECT_EQ(viewer->interaction().selected(), 0) << "a 15-pixel drag is a look, not a click";
}

// A lawn seen from straight above: pixel (x, y) of the 256 x 192 window shows the ground point
// ((x + 0.5 - 128) / s, 0, (y + 0.5 - 96) / s) with s = 192 / (2 * 10 * tan 30) pixels a unit.
TEST(ViewerGl, ARightClickPlantsATreeWhereTheCursorPointsAndDeleteRemovesIt) {
    const std::filesystem::path dir = testing::scratchDirectory("plant");
    testing::writeText(dir / "lawn.json", R"({"camera": {"eye": [0, 10, 0], "target": [0, 0, 0],
        "up": [0, 0, -1]}, "lights": [{"type": "directional", "direction": [0, -1, 0]}],
        "objects": [{"name": "lawn", "mesh": "plane", "material": {"model": "lambert", "rd": 0.5},
                     "transform": [{"scale": 20}]}]})");
    testing::writeText(dir / "plant.txt", "2 click 200 50 right\n");
    viewer::ViewerOptions options;
    options.input = dir / "plant.txt";
    auto viewer = openViewer((dir / "lawn.json").string(), std::move(options));
    frames(*viewer, 4);
    scene::Scene& scene = viewer->scene();
    ASSERT_EQ(scene.objects.size(), 2u) << "one tree planted";
    EXPECT_EQ(scene.objects[1].name, "planted-1");
    const double s = 192.0 / (2.0 * 10.0 * std::tan(glm::radians(30.0)));
    const glm::vec3 expected(static_cast<float>((200.5 - 128.0) / s), 0.0f,
                             static_cast<float>((50.5 - 96.0) / s));
    const glm::mat4 m = scene.worldMatrices(viewer->timeSeconds())[1];
    const glm::vec3 base(m * glm::vec4(0, -1, 0, 1));
    EXPECT_NEAR(base.x, expected.x, 0.01f);
    EXPECT_NEAR(base.y, 0.0f, 0.01f);
    EXPECT_NEAR(base.z, expected.z, 0.01f);
    // Picked afterwards, the same pixel now shows the tree from above.
    render::PickPass pass;
    pass.draw(scene, scene::frameOf(scene, testing::smallSize.aspectRatio(), viewer->timeSeconds()),
              testing::smallSize);
    const std::optional<render::PickHit> hit = pass.at(200, 50);
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->index, 1);
    EXPECT_GT(hit->position.y, 0.5f) << "the crown, above the lawn";

    viewer->handle({.kind = InputKind::CursorMove, .x = 200, .y = 50});
    viewer->handle({.kind = InputKind::MouseButton, .button = 0, .pressed = true});
    viewer->handle({.kind = InputKind::MouseButton, .button = 0, .pressed = false});
    EXPECT_EQ(viewer->interaction().selected(), 1);
    viewer->handle({.kind = InputKind::Key, .key = GLFW_KEY_DELETE, .pressed = true});
    EXPECT_EQ(viewer->scene().objects.size(), 1u) << "Delete removed the tree";
    EXPECT_EQ(viewer->interaction().selected(), -1);
    frames(*viewer, 1);
}

TEST(ViewerGl, TabIntoTheForestAndBackKeepsDrawingWithTimeGoingOn) {
    const auto& builtins = scene::builtinScenes();
    std::size_t forest = 0;
    while (forest < builtins.size() && builtins[forest].name != "forest") {
        ++forest;
    }
    ASSERT_LT(forest, builtins.size());
    ASSERT_GT(forest, 0u);
    const std::string before(builtins[forest - 1].name);
    auto viewer = openViewer(before);
    frames(*viewer, 2);
    viewer->handle({.kind = InputKind::CursorMove, .x = 128, .y = 96});
    viewer->handle({.kind = InputKind::MouseButton, .button = 0, .pressed = true});
    viewer->handle({.kind = InputKind::MouseButton, .button = 0, .pressed = false});
    const double t0 = viewer->timeSeconds();
    viewer->handle({.kind = InputKind::Key, .key = GLFW_KEY_TAB, .pressed = true});
    EXPECT_EQ(viewer->scene().name, "forest");
    EXPECT_EQ(viewer->interaction().selected(), -1) << "nothing of the old scene stays selected";
    const double t = viewer->timeSeconds();
    // `render` draws full detail; the viewer's level of detail would coarsen the trees.
    viewer->renderer().setOptions({.levelOfDetail = false});
    const io::Image shown = viewer->captureFrame();
    EXPECT_GE(viewer->timeSeconds(), t0) << "animation time goes on";
    // What the window shows is the forest as `render` draws it at that time: the programs
    // observe the new scene's camera and lights, none of the old one's.
    render::Renderer headless;
    scene::Scene forestScene = scene::loadBuiltinScene("forest");
    const io::Image expected =
        render::renderOffscreen(headless, forestScene, {shown.width(), shown.height()}, t);
    EXPECT_LT(testing::countDifferent(shown, expected),
              static_cast<std::size_t>(shown.width() * shown.height()) / 200);
    // And round again to where it started, through every other built-in scene.
    for (std::size_t i = 1; i < builtins.size(); ++i) {
        viewer->handle({.kind = InputKind::Key, .key = GLFW_KEY_TAB, .pressed = true});
        viewer->frame();
    }
    EXPECT_EQ(viewer->scene().name, before);
    EXPECT_GT(viewer->timeSeconds(), t);
    EXPECT_TRUE(viewer->error().empty()) << viewer->error();
}

int yellowPixels(const io::Image& image) {
    int count = 0;
    for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width(); ++x) {
            const io::Rgba p = image.at(x, y);
            count += p.r > 200 && p.g > 200 && p.b < 120 ? 1 : 0;
        }
    }
    return count;
}

// A box carried by a group along a closed Bezier loop: selecting the box (the group's child)
// and pressing B draws its carrier's curve in yellow over a grey lawn.
TEST(ViewerGl, BShowsTheSelectedObjectsBezierCurve) {
    const std::filesystem::path dir = testing::scratchDirectory("curve");
    testing::writeText(dir / "cart.json", R"({"camera": {"eye": [0, 10, 0], "target": [0, 0, 0],
        "up": [0, 0, -1]}, "lights": [{"type": "directional", "direction": [0, -1, 0]}],
        "objects": [{"name": "lawn", "mesh": "plane", "material": {"model": "lambert", "rd": 0.4},
                     "transform": [{"scale": 20}]},
                    {"name": "cart", "transform": [{"bezier": {"points": [[0, 0.5, 0], [3, 0.5, 0],
                       [3, 0.5, 3], [0, 0.5, 3], [-3, 0.5, 3], [-3, 0.5, 0], [0, 0.5, 0]],
                       "period": 10}}],
                     "children": [{"name": "box", "mesh": "cube", "material": {"model": "lambert", "rd": [0.2, 0.2, 0.9]},
                                   "transform": [{"scale": 0.5}]}]}]})");
    auto viewer = openViewer((dir / "cart.json").string());
    frames(*viewer, 1);
    viewer->handle({.kind = InputKind::CursorMove, .x = 128, .y = 96});
    viewer->handle({.kind = InputKind::MouseButton, .button = 0, .pressed = true});
    viewer->handle({.kind = InputKind::MouseButton, .button = 0, .pressed = false});
    EXPECT_EQ(viewer->interaction().selected(), 2) << "the box";
    const int before = yellowPixels(viewer->captureFrame());
    viewer->handle({.kind = InputKind::Key, .key = GLFW_KEY_B, .pressed = true});
    const int after = yellowPixels(viewer->captureFrame());
    std::printf("[ measured ] yellow curve pixels: %d without B, %d with B\n", before, after);
    EXPECT_EQ(before, 0);
    EXPECT_GT(after, 100) << "the curve runs some 20 units across the picture";
}

} // namespace
} // namespace shadelab
