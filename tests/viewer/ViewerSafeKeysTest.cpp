// SPDX-License-Identifier: MIT
// The keys that could lose work, through replayed input (docs/viewer.md): R and S act on the
// gizmo whenever an object is selected, reload is F5 (or Ctrl+R) and asks before it discards
// edits, and Ctrl+S names the saved scene after its file, with paths relative to it.

#include <fstream>
#include <iterator>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "ViewerTestSupport.h"
#include "scene/SceneLoader.h"

namespace shadelab {
namespace {

using testing::frames;
using testing::openViewer;

// East of four-spheres, where the gizmo tests click it (ViewerGizmoTest.cpp).
const double eastX = 128.0 + 2.0 * 192.0 / (2.0 * 8.0 * std::tan(glm::radians(30.0)));

std::unique_ptr<viewer::Viewer> replayed(const std::string& name, const std::string& scene,
                                         const std::string& input, int count,
                                         viewer::ViewerOptions options = {}) {
    const std::filesystem::path dir = testing::scratchDirectory(name);
    testing::writeText(dir / "input.txt", input);
    options.input = dir / "input.txt";
    auto viewer = openViewer(scene, std::move(options));
    frames(*viewer, count);
    return viewer;
}

std::string press(int frame, const std::string& key) {
    const std::string f = std::to_string(frame);
    return f + " key " + key + " down\n" + f + " key " + key + " up\n";
}

TEST(ViewerGlSafeKeys, RAfterAClickTurnsTheSelectionAndKeepsTheUndoHistory) {
    // The issue's replay: 5, click, R, Ctrl+Z. R once reloaded the scene and cleared the
    // history, so Ctrl+Z found nothing to undo.
    const lighting::ModelId before = scene::loadBuiltinScene("four-spheres").materialOf(0).model;
    const std::string input = press(1, "5") + "2 click " + std::to_string(eastX) + " 96\n" +
                              press(3, "R") + "4 key CTRL down\n" + press(4, "Z") +
                              "4 key CTRL up\n";
    const auto viewer = replayed("safe-r", "four-spheres", input, 6);
    // R chose the rings (undo then put back the selection of before the 5: none).
    EXPECT_EQ(viewer->gizmo().mode(), viewer::GizmoMode::Rotate);
    EXPECT_EQ(viewer->scene().materialOf(0).model, before) << "Ctrl+Z undid the 5";
    EXPECT_EQ(viewer->history().redoCount(), 1u);
}

TEST(ViewerGlSafeKeys, SWithASelectionScalesInsteadOfFlyingBack) {
    const glm::vec3 eye = scene::loadBuiltinScene("four-spheres").camera.desc().eye;
    const std::string input = "1 click " + std::to_string(eastX) + " 96\n2 key S down\n";
    const auto viewer = replayed("safe-s", "four-spheres", input, 8);
    EXPECT_EQ(viewer->gizmo().mode(), viewer::GizmoMode::Scale);
    EXPECT_EQ(viewer->scene().camera.desc().eye, eye) << "S held six frames flew nowhere";
}

TEST(ViewerGlSafeKeys, F5AsksBeforeItDiscardsEditsAndReloadsOnTheSecondPress) {
    // One viewer at a time: ImGui has one backend.
    {
        const auto asked = replayed("safe-f5-asks", "four-spheres",
                                    press(1, "5") + press(2, "F5") + press(3, "R"), 5);
        EXPECT_NE(asked->error().find("not saved"), std::string::npos) << asked->error();
        EXPECT_EQ(asked->history().undoCount(), 1u) << "the edit is still there";
    }
    {
        const auto reloaded = replayed("safe-f5-twice", "four-spheres",
                                       press(1, "5") + press(2, "F5") + press(3, "F5"), 5);
        EXPECT_EQ(reloaded->history().undoCount(), 0u) << "the second F5 reloaded";
        EXPECT_EQ(reloaded->scene().materialOf(0).model,
                  scene::loadBuiltinScene("four-spheres").materialOf(0).model);
    }
    // Nothing to lose: one Ctrl+R reloads, and asks nothing.
    const auto clean = replayed("safe-ctrl-r", "four-spheres",
                                "1 key CTRL down\n" + press(1, "R") + "1 key CTRL up\n", 3);
    EXPECT_EQ(clean->error(), "");
}

TEST(ViewerGlSafeKeys, CtrlSNamesTheSceneAfterItsFileWithPathsRelativeToIt) {
    const std::filesystem::path dir = testing::scratchDirectory("safe-save");
    std::filesystem::create_directories(dir / "scenes" / "models");
    std::filesystem::create_directories(dir / "out");
    testing::writeText(dir / "scenes" / "models" / "tri.obj",
                       "v -1 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    testing::writeText(dir / "scenes" / "mine.json", R"({"format": 1, "name": "original",
        "camera": {"eye": [0, 0.5, 4], "target": [0, 0.5, 0]},
        "lights": [{"type": "point", "position": [0, 2, 3]}],
        "objects": [{"name": "tri", "mesh": {"file": "models/tri.obj"},
                     "material": {"model": "lambert"}}]})");
    viewer::ViewerOptions options;
    options.saveScene = dir / "out" / "kept.json";
    const auto viewer =
        replayed("safe-save-input", (dir / "scenes" / "mine.json").string(),
                 "1 key CTRL down\n" + press(1, "S") + "1 key CTRL up\n", 3, std::move(options));
    std::ifstream in(dir / "out" / "kept.json");
    ASSERT_TRUE(in) << viewer->error();
    const nlohmann::json saved = nlohmann::json::parse(in);
    EXPECT_EQ(saved["name"], "kept") << "render kept.json writes kept.png, not original.png";
    EXPECT_EQ(saved["objects"][0]["mesh"]["file"], "../scenes/models/tri.obj");
    EXPECT_EQ(scene::loadScene((dir / "out" / "kept.json").string()).objects.size(), 1u);
}

} // namespace
} // namespace shadelab
