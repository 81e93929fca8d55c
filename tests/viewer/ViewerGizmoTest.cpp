// SPDX-License-Identifier: MIT
// The object gizmo (docs/viewer.md, The object gizmo), through replayed input: east of
// four-spheres selected, then T, R or S and a drag of a handle. Seen from 8 above with fovY 60
// in the 256 x 192 window, the plane y = 0 has s = 20.7846 pixels a unit; east's centre
// (2, 0, 0) shows at (128 + 2 s, 96), x grows to the right and z downwards. The handles are
// 0.2 of the height long: 38.4 pixels.

#include <cmath>
#include <cstdio>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>

#include "ViewerTestSupport.h"
#include "io/PngFile.h"
#include "scene/SceneLoader.h"

namespace shadelab {
namespace {

using testing::frames;
using testing::openViewer;

const double perUnit = 192.0 / (2.0 * 8.0 * std::tan(glm::radians(30.0)));
const double eastX = 128.0 + 2.0 * perUnit, eastY = 96.0;

// Select east (frame 1), show the handles with `keys` (frame 2), press at `from` (frame 4),
// move to the points of `path` one frame each, let go and save.
std::string replay(const std::string& keys, glm::dvec2 from, const std::vector<glm::dvec2>& path,
                   bool shift = false) {
    char line[96];
    std::string text = "1 click " + std::to_string(eastX) + " 96\n" + keys;
    std::snprintf(line, sizeof line, "3 mouse move %.4f %.4f\n4 mouse down left\n", from.x, from.y);
    text += line;
    int frame = 5;
    if (shift) {
        text += "5 key LEFT_SHIFT down\n";
    }
    for (const glm::dvec2& p : path) {
        std::snprintf(line, sizeof line, "%d mouse move %.4f %.4f\n", frame++, p.x, p.y);
        text += line;
    }
    const std::string f = std::to_string(frame);
    text += f + " mouse up left\n" + f + " key LEFT_SHIFT up\n";
    text += f + " key CTRL down\n" + f + " key S down\n" + f + " key S up\n" + f + " key CTRL up\n";
    return text;
}

struct Dragged {
    std::unique_ptr<viewer::Viewer> viewer;
    glm::mat4 world{1.0f};
    scene::Placement placement;
    std::filesystem::path saved;
};

Dragged drag(const std::string& name, const std::string& keys, glm::dvec2 from,
             const std::vector<glm::dvec2>& path, bool shift = false) {
    const std::filesystem::path dir = testing::scratchDirectory(name);
    testing::writeText(dir / "drag.txt", replay(keys, from, path, shift));
    viewer::ViewerOptions options;
    options.input = dir / "drag.txt";
    options.saveScene = dir / "saved.json";
    Dragged result{openViewer("four-spheres", std::move(options)), {}, {}, dir / "saved.json"};
    frames(*result.viewer, 6 + static_cast<int>(path.size()));
    result.world = result.viewer->scene().worldMatrices(0.0)[0];
    result.placement = result.viewer->scene().objects[0].placement;
    return result;
}

void expectSavedAsShown(const Dragged& d) {
    ASSERT_TRUE(std::filesystem::exists(d.saved)) << d.viewer->error();
    const glm::mat4 read = scene::loadScene(d.saved.string()).worldMatrices(0.0)[0];
    for (int c = 0; c < 4; ++c) {
        for (int r = 0; r < 4; ++r) {
            EXPECT_NEAR(read[c][r], d.world[c][r], 1e-5f) << "Ctrl+S: column " << c << " row " << r;
        }
    }
}

TEST(ViewerGlGizmo, TheXArrowMovesEastAlongXUnderTheCursor) {
    // Pressed on the arrow 20 px out, dragged 40 px right in two moves.
    const Dragged d = drag("gizmo-move", "2 key T down\n2 key T up\n", {eastX + 20, eastY},
                           {{eastX + 40, eastY}, {eastX + 60, eastY}});
    ASSERT_EQ(d.viewer->interaction().selected(), 0);
    const double expected = 40.0 / perUnit;
    std::printf("[ measured ] moved by (%.5f, %.5f, %.5f), expected (%.5f, 0, 0)\n",
                d.placement.offset.x, d.placement.offset.y, d.placement.offset.z, expected);
    EXPECT_NEAR(d.world[3].x, 2.0 + expected, 1e-3);
    EXPECT_NEAR(d.world[3].y, 0.0, 1e-3);
    EXPECT_NEAR(d.world[3].z, 0.0, 1e-3);
    EXPECT_NEAR(d.world[0].x, 1.0, 1e-6) << "not turned";
    EXPECT_FLOAT_EQ(d.viewer->camera().yawDegrees(), 0.0f) << "the drag turns no camera";
    EXPECT_EQ(d.viewer->history().undoCount(), 1u) << "one drag, one step";
    expectSavedAsShown(d);
    EXPECT_TRUE(d.viewer->apply(viewer::Undo{}));
    EXPECT_TRUE(d.viewer->scene().objects[0].placement.isIdentity()) << "undone";
}

TEST(ViewerGlGizmo, ShiftSnapsTheMoveToQuarterUnits) {
    const Dragged d = drag("gizmo-snap", "2 key T down\n2 key T up\n", {eastX + 20, eastY},
                           {{eastX + 60, eastY}}, true);
    EXPECT_NEAR(d.world[3].x, 4.0, 1e-6) << "1.92 snapped to 2";
}

TEST(ViewerGlGizmo, TheYRingTurnsEastAboutItsOrigin) {
    // R (after T) shows the rings; the y ring faces the camera: a circle of 38.4 px. Pressed
    // at 45 degrees (screen), dragged round to 135: in the world, -90 degrees about +y.
    const double radius = 0.2 * 192.0, c = std::cos(glm::radians(45.0)) * radius;
    const Dragged d =
        drag("gizmo-turn", "2 key T down\n2 key T up\n2 key R down\n2 key R up\n",
             {eastX + c, eastY + c}, {{eastX, eastY + radius}, {eastX - c, eastY + c}});
    const glm::mat4 expected = glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(2, 0, 0)),
                                           glm::radians(-90.0f), glm::vec3(0, 1, 0));
    std::printf("[ measured ] east's x axis now (%.5f, %.5f, %.5f), expected (0, 0, 1)\n",
                d.world[0].x, d.world[0].y, d.world[0].z);
    for (int col = 0; col < 4; ++col) {
        for (int row = 0; row < 4; ++row) {
            EXPECT_NEAR(d.world[col][row], expected[col][row], 1e-3) << col << ", " << row;
        }
    }
    expectSavedAsShown(d);
}

TEST(ViewerGlGizmo, TheXBoxScalesEastAlongItsOwnX) {
    // S shows the boxes; pressed on the x shaft 20 px out, dragged 30 px further.
    const Dragged d = drag("gizmo-scale", "2 key T down\n2 key T up\n2 key S down\n2 key S up\n",
                           {eastX + 20, eastY}, {{eastX + 35, eastY}, {eastX + 50, eastY}});
    const double expected = 50.0 / 20.0; // the cursor's distance from the centre, grown
    std::printf("[ measured ] scale (%.5f, %.5f, %.5f), expected (%.5f, 1, 1)\n",
                d.placement.scale.x, d.placement.scale.y, d.placement.scale.z, expected);
    EXPECT_NEAR(d.world[0].x, expected, 1e-3);
    EXPECT_NEAR(d.world[1].y, 1.0, 1e-6);
    EXPECT_NEAR(d.world[3].x, 2.0, 1e-6) << "about its own origin";
    expectSavedAsShown(d);
}

TEST(ViewerGlGizmo, TheHandlesAreDrawnInTheAxisColoursAndGoAgainWithT) {
    const std::filesystem::path dir = testing::scratchDirectory("gizmo-draw");
    testing::writeText(dir / "show.txt",
                       "1 click " + std::to_string(eastX) + " 96\n3 key T down\n3 key T up\n");
    viewer::ViewerOptions options;
    options.input = dir / "show.txt";
    auto viewer = openViewer("four-spheres", std::move(options));
    frames(*viewer, 2);
    const io::Image selected = viewer->captureFrame(); // frame 2: outlined, no handles
    const io::Image shown = viewer->captureFrame();    // 3: T
    io::writePng(dir / "gizmo.png", shown);
    std::printf("[ measured ] the handles: %s\n", (dir / "gizmo.png").string().c_str());
    // Along the x arrow's shaft, red; along z's (screen down), blue.
    const io::Rgba x = shown.at(static_cast<int>(eastX) + 20, 96);
    const io::Rgba z = shown.at(static_cast<int>(eastX), 96 + 20);
    EXPECT_GT(x.r, 200);
    EXPECT_LT(x.g, 100);
    EXPECT_GT(z.b, 200);
    EXPECT_LT(z.r, 100);
    EXPECT_GT(testing::countDifferent(shown, selected, 0), 100u);
    viewer->handle({.kind = viewer::InputKind::Key, .key = 'T', .pressed = true});
    viewer->handle({.kind = viewer::InputKind::Key, .key = 'T', .pressed = false});
    const io::Image hidden = viewer->captureFrame();
    EXPECT_EQ(testing::countDifferent(hidden, selected, 0), 0u) << "T again hides them";
}

} // namespace
} // namespace shadelab
