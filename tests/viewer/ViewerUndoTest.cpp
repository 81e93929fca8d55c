// SPDX-License-Identifier: MIT
// Undo and redo in the viewer (docs/viewer.md, Undo and redo), through replayed input: the
// ground deleted and given back to the pixel and to the saved file, redo, the bound of the
// history, a light drag as one step, a plant and a model key, and the panel's commands.

#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "ViewerTestSupport.h"

namespace shadelab {
namespace {

using testing::frames;
using testing::openViewer;

const char* const ctrlZ = "key CTRL down\n{f} key Z down\n{f} key Z up\n{f} key CTRL up\n";

// "F key CTRL down", ... : one chord at frame F.
std::string chord(int frame, const std::string& keys) {
    const std::string f = std::to_string(frame);
    std::string pattern = keys;
    for (std::size_t at = pattern.find("{f}"); at != std::string::npos; at = pattern.find("{f}")) {
        pattern.replace(at, 3, f);
    }
    return f + " " + pattern;
}

std::string undoAt(int frame) {
    return chord(frame, ctrlZ);
}
std::string redoAt(int frame) {
    return chord(frame, "key CTRL down\n{f} key LEFT_SHIFT down\n{f} key Z down\n{f} key Z up\n"
                        "{f} key LEFT_SHIFT up\n{f} key CTRL up\n");
}
std::string saveAt(int frame) {
    return chord(frame, "key CTRL down\n{f} key S down\n{f} key S up\n{f} key CTRL up\n");
}

std::string readText(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

viewer::ViewerOptions replaying(const std::filesystem::path& dir, const std::string& replay) {
    testing::writeText(dir / "replay.txt", replay);
    viewer::ViewerOptions options;
    options.input = dir / "replay.txt";
    options.saveScene = dir / "saved.json";
    options.fixedDtSeconds = 0.0; // the meshes spin: time stands still, so frames compare
    return options;
}

TEST(ViewerGlUndo, TheDeletedGroundComesBackToThePixelAndTheFileAndRedoDeletesItAgain) {
    const std::filesystem::path dir = testing::scratchDirectory("undo-ground");
    auto viewer =
        openViewer("meshes", replaying(dir, saveAt(0) + "1 click 128 185\n" +
                                                "3 key DEL down\n3 key DEL up\n" + undoAt(5) +
                                                redoAt(7) + undoAt(9) + saveAt(10)));
    frames(*viewer, 1);
    const std::string original = readText(dir / "saved.json");
    ASSERT_FALSE(original.empty()) << viewer->error();
    const int ground = viewer->scene().objectIndex("ground");
    const std::size_t count = viewer->scene().objects.size();
    ASSERT_GE(ground, 0);
    frames(*viewer, 1);
    ASSERT_EQ(viewer->interaction().selected(), ground) << "the click at the bottom hits it";
    const io::Image selected = viewer->captureFrame(); // frame 2
    const io::Image deleted = viewer->captureFrame();  // 3
    EXPECT_EQ(viewer->scene().objectIndex("ground"), -1);
    EXPECT_EQ(viewer->scene().objects.size(), count - 1);
    EXPECT_GT(testing::countDifferent(deleted, selected, 2), 1000u) << "the ground was large";
    frames(*viewer, 1);
    const io::Image undone = viewer->captureFrame(); // 5
    EXPECT_EQ(viewer->scene().objects.size(), count);
    EXPECT_EQ(viewer->scene().objectIndex("ground"), ground);
    EXPECT_EQ(viewer->interaction().selected(), ground) << "it comes back selected";
    EXPECT_EQ(testing::countDifferent(undone, selected, 0), 0u) << "to the pixel";
    frames(*viewer, 1);
    const io::Image redone = viewer->captureFrame(); // 7
    EXPECT_EQ(viewer->scene().objectIndex("ground"), -1);
    EXPECT_EQ(testing::countDifferent(redone, deleted, 0), 0u);
    frames(*viewer, 3); // 8, 9: undo, 10: save
    EXPECT_EQ(readText(dir / "saved.json"), original) << "the saved file is the original's";
    EXPECT_EQ(viewer->history().undoCount(), 0u);
    EXPECT_EQ(viewer->history().redoCount(), 1u);
    EXPECT_TRUE(viewer->error().empty()) << viewer->error();
}

TEST(ViewerGlUndo, TheHistoryKeepsTheLast100Edits) {
    const std::filesystem::path dir = testing::scratchDirectory("undo-bound");
    // 120 edits, F and G in turns, then 105 undos: the last 100 are undone, 5 find nothing.
    std::string replay;
    for (int frame = 0; frame < 60; ++frame) {
        const std::string f = std::to_string(frame);
        replay += f + " key F down\n" + f + " key F up\n" + f + " key G down\n" + f + " key G up\n";
    }
    for (int i = 0; i < 105; ++i) {
        replay += undoAt(60);
    }
    auto viewer = openViewer("four-spheres", replaying(dir, replay));
    frames(*viewer, 60);
    EXPECT_EQ(viewer->history().undoCount(), viewer::EditHistory::defaultLimit);
    EXPECT_EQ(viewer->history().limit(), 100u);
    EXPECT_EQ(viewer->scene().materialOf(0).shading, lighting::Shading::Gouraud);
    frames(*viewer, 1);
    EXPECT_EQ(viewer->history().undoCount(), 0u);
    EXPECT_EQ(viewer->history().redoCount(), 100u);
    // What 100 undos leave: the 20 oldest edits done, the 20th a G; redo does the 21st, an F.
    EXPECT_EQ(viewer->scene().materialOf(0).shading, lighting::Shading::Gouraud);
    EXPECT_TRUE(viewer->apply(viewer::Redo{}));
    EXPECT_EQ(viewer->scene().materialOf(0).shading, lighting::Shading::Flat);
}

TEST(ViewerGlUndo, ALightDragIsOneStepAndAPlantAndAModelKeyComeOffToo) {
    const std::filesystem::path dir = testing::scratchDirectory("undo-drag");
    // The drag of ViewerLightsTest (the light from the origin to (1.92, 0, 0.96)), undone and
    // redone; then key 5 and its undo.
    const std::string replay = "1 key M down\n1 key M up\n2 mouse move 130 95\n"
                               "3 mouse down left\n4 mouse move 150 105\n5 mouse move 170 115\n"
                               "6 mouse up left\n" +
                               undoAt(7) + redoAt(8) + "9 key 5 down\n9 key 5 up\n" + undoAt(10);
    auto viewer = openViewer("four-spheres", replaying(dir, replay));
    const lighting::Material before = viewer->scene().materialOf(0);
    frames(*viewer, 7);
    const glm::vec3 moved = viewer->scene().lights.lights()[0].position;
    EXPECT_GT(moved.x, 1.9f);
    EXPECT_EQ(viewer->history().undoCount(), 1u) << "two moves, one step";
    frames(*viewer, 1);
    EXPECT_EQ(viewer->scene().lights.lights()[0].position, glm::vec3(0.0f));
    frames(*viewer, 1);
    EXPECT_EQ(viewer->scene().lights.lights()[0].position, moved);
    frames(*viewer, 1);
    EXPECT_NE(viewer->scene().materialOf(0).model, before.model);
    frames(*viewer, 1);
    EXPECT_EQ(viewer->scene().materialOf(0), before) << "the model and its preset undone";
    EXPECT_EQ(viewer->scene().lights.lights()[0].position, moved) << "the drag stays";
}

TEST(ViewerGlUndo, APlantAndThePanelsCommandsAreUndone) {
    const std::filesystem::path dir = testing::scratchDirectory("undo-plant");
    auto viewer = openViewer("meshes", replaying(dir, "1 click 128 185 right\n" + undoAt(2)));
    const std::size_t count = viewer->scene().objects.size();
    frames(*viewer, 2);
    ASSERT_EQ(viewer->scene().objects.size(), count + 1) << "planted";
    frames(*viewer, 1);
    EXPECT_EQ(viewer->scene().objects.size(), count) << "and gone again";
    // The panel asks for these; each is one step.
    scene::Light light = viewer->scene().lights.lights()[0];
    const scene::Light original = light;
    light.color = glm::vec3(0.25f);
    EXPECT_TRUE(viewer->apply(viewer::SetLight{0, light}));
    EXPECT_TRUE(viewer->apply(viewer::SetAmbient{glm::vec3(0.5f)}));
    scene::ShadowMaps maps;
    maps.size = 512;
    EXPECT_TRUE(viewer->apply(viewer::SetShadowMaps{maps}));
    EXPECT_EQ(viewer->history().undoCount(), 3u);
    EXPECT_TRUE(viewer->apply(viewer::Undo{}));
    EXPECT_EQ(viewer->scene().shadowMaps, scene::ShadowMaps{});
    EXPECT_TRUE(viewer->apply(viewer::Undo{}));
    EXPECT_TRUE(viewer->apply(viewer::Undo{}));
    EXPECT_EQ(viewer->scene().lights.lights()[0], original);
    EXPECT_FALSE(viewer->apply(viewer::Undo{})) << "nothing left";
}

} // namespace
} // namespace shadelab
