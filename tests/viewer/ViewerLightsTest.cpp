// SPDX-License-Identifier: MIT
// Moving lights in the viewer (docs/viewer.md, Lights): M shows a marker at each point and spot
// light, exactly where the light projects, and a replayed drag of a marker moves its light in
// the plane through it that faces the camera, so it stays under the cursor; the Observer
// uploads the moved light, and Ctrl+S saves it.

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include <glm/trigonometric.hpp>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "ViewerTestSupport.h"
#include "scene/SceneLoader.h"

namespace shadelab {
namespace {

using testing::frames;
using testing::openViewer;
using viewer::InputKind;
using viewer::LightEditor;

// Seen from 8 above with fovY 60 in the 192-pixel-high window, the plane y = 0 has
// 192 / (2 * 8 * tan 30) = 20.7846 pixels a unit; the window's centre (128, 96) shows the
// origin, x grows to the right and z downwards (up is -z).
const double pixelsPerUnit = 192.0 / (2.0 * 8.0 * std::tan(glm::radians(30.0)));

bool isMarker(const io::Rgba& p, const glm::vec3& color) {
    return std::abs(p.r - color.r * 255.0f) <= 3.0f && std::abs(p.g - color.g * 255.0f) <= 3.0f &&
           std::abs(p.b - color.b * 255.0f) <= 3.0f;
}

struct Box {
    int count = 0, left = 1 << 20, right = -1, top = 1 << 20, bottom = -1;
};
Box markerPixels(const io::Image& image, const glm::vec3& color) {
    Box box;
    for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width(); ++x) {
            if (isMarker(image.at(x, y), color)) {
                ++box.count;
                box.left = std::min(box.left, x);
                box.right = std::max(box.right, x);
                box.top = std::min(box.top, y);
                box.bottom = std::max(box.bottom, y);
            }
        }
    }
    return box;
}

TEST(ViewerGlLights, AReplayedDragMovesTheLightUnderTheCursorAndCtrlSSavesIt) {
    const std::filesystem::path dir = testing::scratchDirectory("drag-light");
    // The light at the origin has its marker at the window's centre. Grabbed 2 px off it,
    // dragged by (+40, +20) px in two moves, let go, saved.
    testing::writeText(dir / "drag.txt", "1 key M down\n1 key M up\n"
                                         "2 mouse move 130 95\n3 mouse down left\n"
                                         "4 mouse move 150 105\n5 mouse move 170 115\n"
                                         "6 mouse up left\n"
                                         "7 key CTRL down\n7 key S down\n7 key S up\n"
                                         "7 key CTRL up\n");
    viewer::ViewerOptions options;
    options.input = dir / "drag.txt";
    options.saveScene = dir / "moved.json";
    auto viewer = openViewer("four-spheres", std::move(options));
    frames(*viewer, 3);
    const std::size_t uploadsBefore = viewer->renderer().sharedUniforms().lightUploads();
    const float yawBefore = viewer->camera().yawDegrees();
    frames(*viewer, 6);
    const glm::vec3 expected(static_cast<float>(40.0 / pixelsPerUnit), 0.0f,
                             static_cast<float>(20.0 / pixelsPerUnit));
    const glm::vec3 moved = viewer->scene().lights.lights()[0].position;
    std::printf("[ measured ] dragged light at (%.5f, %.5f, %.5f), expected (%.5f, 0, %.5f)\n",
                moved.x, moved.y, moved.z, expected.x, expected.z);
    EXPECT_NEAR(moved.x, expected.x, 1e-3f);
    EXPECT_NEAR(moved.y, 0.0f, 1e-3f) << "it stays in the plane facing the camera";
    EXPECT_NEAR(moved.z, expected.z, 1e-3f);
    EXPECT_EQ(viewer->lightEditor().selected(), 0);
    EXPECT_FALSE(viewer->lightEditor().dragging());
    EXPECT_FLOAT_EQ(viewer->camera().yawDegrees(), yawBefore) << "holding a light turns nothing";
    EXPECT_EQ(viewer->interaction().selected(), -1) << "nor does it click";
    EXPECT_GT(viewer->renderer().sharedUniforms().lightUploads(), uploadsBefore)
        << "the move went through the LightSet, so the Observer uploaded it";
    // And the marker is now where the moved light projects: under the cursor's offset.
    const LightEditor::Projected p = *LightEditor::project(viewer->scene(), testing::smallSize, 0);
    EXPECT_NEAR(p.x, 128.0 + 40.0, 1e-2);
    EXPECT_NEAR(p.y, 96.0 + 20.0, 1e-2);

    ASSERT_TRUE(std::filesystem::exists(dir / "moved.json")) << viewer->error();
    const scene::Scene saved = scene::loadScene((dir / "moved.json").string());
    ASSERT_EQ(saved.lights.lights().size(), 1u);
    const glm::vec3 kept = saved.lights.lights()[0].position;
    EXPECT_NEAR(kept.x, moved.x, 1e-6f);
    EXPECT_NEAR(kept.y, moved.y, 1e-6f);
    EXPECT_NEAR(kept.z, moved.z, 1e-6f);
}

TEST(ViewerGlLights, MarkersAreDrawnWhereTheLightsProjectAndNotWhenOff) {
    const std::filesystem::path dir = testing::scratchDirectory("markers");
    // Two lights: one at the origin (the window's centre) and one at (2, 0, -1), which
    // projects to (128 + 2 s, 96 - s) with s = 20.7846: pixel (169, 75). A directional light
    // has no place and no marker.
    testing::writeText(dir / "two.json", R"({"camera": {"eye": [0, 8, 0], "target": [0, 0, 0],
        "up": [0, 0, -1]},
        "lights": [{"type": "point", "position": [0, 0, 0]},
                   {"type": "point", "position": [2, 0, -1]},
                   {"type": "directional", "direction": [0, -1, 0], "color": 0.2}],
        "objects": [{"mesh": "sphere", "material": {"model": "lambert", "rd": 0.5},
                     "transform": [{"translate": [-2, 0, 0]}, {"scale": 0.8}]}]})");
    auto viewer = openViewer((dir / "two.json").string());
    viewer->frame();
    const io::Image off = viewer->captureFrame();
    EXPECT_EQ(markerPixels(off, LightEditor::markerColor).count, 0);
    viewer->handle({.kind = InputKind::Key, .key = GLFW_KEY_M, .pressed = true});
    viewer->handle({.kind = InputKind::Key, .key = GLFW_KEY_M, .pressed = false});
    ASSERT_TRUE(viewer->lightEditor().showsMarkers());
    viewer->lightEditor().select(1);
    const io::Image on = viewer->captureFrame();
    // Light 0: a 9 x 9 square centred on pixel (128, 96).
    const Box plain = markerPixels(on, LightEditor::markerColor);
    std::printf("[ measured ] marker of light 0: %d pixels in x %d-%d, y %d-%d\n", plain.count,
                plain.left, plain.right, plain.top, plain.bottom);
    EXPECT_EQ(plain.count, 81);
    EXPECT_EQ(plain.left, 124);
    EXPECT_EQ(plain.right, 132);
    EXPECT_EQ(plain.top, 92);
    EXPECT_EQ(plain.bottom, 100);
    // Light 1, selected: a 13 x 13 orange square centred on pixel (169, 75).
    const int x1 = static_cast<int>(std::floor(128.0 + 2.0 * pixelsPerUnit));
    const int y1 = static_cast<int>(std::floor(96.0 - pixelsPerUnit));
    ASSERT_EQ(x1, 169);
    ASSERT_EQ(y1, 75);
    const Box chosen = markerPixels(on, LightEditor::selectedMarkerColor);
    std::printf("[ measured ] marker of light 1 (selected): %d pixels in x %d-%d, y %d-%d\n",
                chosen.count, chosen.left, chosen.right, chosen.top, chosen.bottom);
    EXPECT_EQ(chosen.count, 169);
    EXPECT_EQ(chosen.left, x1 - 6);
    EXPECT_EQ(chosen.right, x1 + 6);
    EXPECT_EQ(chosen.top, y1 - 6);
    EXPECT_EQ(chosen.bottom, y1 + 6);
    // Away from the markers (and their one-pixel border) the picture is what it was.
    std::size_t changedElsewhere = 0;
    for (int y = 0; y < on.height(); ++y) {
        for (int x = 0; x < on.width(); ++x) {
            const bool nearFirst = std::abs(x - 128) <= 5 && std::abs(y - 96) <= 5;
            const bool nearSecond = std::abs(x - x1) <= 7 && std::abs(y - y1) <= 7;
            const io::Rgba a = on.at(x, y), b = off.at(x, y);
            if (!nearFirst && !nearSecond && (a.r != b.r || a.g != b.g || a.b != b.b)) {
                ++changedElsewhere;
            }
        }
    }
    EXPECT_EQ(changedElsewhere, 0u);
    // M again: gone.
    viewer->handle({.kind = InputKind::Key, .key = GLFW_KEY_M, .pressed = true});
    viewer->handle({.kind = InputKind::Key, .key = GLFW_KEY_M, .pressed = false});
    const io::Image offAgain = viewer->captureFrame();
    EXPECT_EQ(testing::countDifferent(offAgain, off, 0), 0u);
}

} // namespace
} // namespace shadelab
