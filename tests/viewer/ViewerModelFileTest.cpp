// SPDX-License-Identifier: MIT
// The viewer and a model file (docs/viewer.md, "Model files"): the file is read again when it
// changes on disk, a mistake in it leaves the last good picture and shows its located line,
// the parameters keep their values across a reload and undo as any edit, and Ctrl+S writes
// the model as the file, relative to the saved scene.

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>

#include "ViewerTestSupport.h"
#include "lighting/ModelFile.h"
#include "scene/SceneEdits.h"
#include "viewer/ModelFileWatcher.h"

namespace shadelab {
namespace {

std::string modelText(const std::string& colour, const std::string& body) {
    return "analytic\n::begin parameters\ncolor rd " + colour +
           "\nfloat k 0 4 1\nbool on 1\n::end parameters\n::begin shader\n"
           "vec3 lighting(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y) {\n" + // line 8
           body +
           "\n}\n::end shader\n"; // body: line 10
}

const std::string lit = "    return on ? k * rd * max(dot(N, L), 0.0) : vec3(0.0);";

// Writes the file with a modification time later than any before, as an editor's save is.
void save(const std::filesystem::path& file, const std::string& text) {
    static auto when = std::filesystem::file_time_type::clock::now();
    when += std::chrono::seconds(2);
    testing::writeText(file, text);
    std::filesystem::last_write_time(file, when);
}

std::string readText(const std::filesystem::path& file) {
    std::ifstream in(file);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(ModelFileWatcher, AFileIsChangedWhenItsTimeMovesAndNotWhenFirstSeen) {
    const std::filesystem::path dir = testing::scratchDirectory("model-file-watcher");
    save(dir / "m.brdf", modelText("0.8 0.2 0.2", lit));
    const auto file = lighting::loadModelFile(dir / "m.brdf");
    viewer::ModelFileWatcher watcher;
    EXPECT_TRUE(watcher.changed({file, file}).empty()) << "first seen";
    EXPECT_TRUE(watcher.changed({file}).empty()) << "untouched";
    save(dir / "m.brdf", modelText("0.8 0.2 0.2", lit));
    EXPECT_EQ(watcher.changed({file, file}).size(), 1u) << "one file, however many use it";
    EXPECT_TRUE(watcher.changed({file}).empty()) << "once";
    std::filesystem::remove(dir / "m.brdf");
    EXPECT_TRUE(watcher.changed({file}).empty()) << "gone while being saved is no change";
}

TEST(ViewerGlModelFile, AChangedFileIsReadAgainAndAMistakeKeepsTheLastGoodPicture) {
    const std::filesystem::path dir = testing::scratchDirectory("model-file-reload");
    std::filesystem::create_directories(dir / "models");
    std::filesystem::create_directories(dir / "saved");
    const std::filesystem::path file = dir / "models" / "m.brdf";
    save(file, modelText("0.8 0.2 0.2", lit));
    testing::writeText(dir / "scene.json",
                       R"({"camera": {"eye": [0, 0, 4], "target": [0, 0, 0]},
                           "lights": [{"type": "point", "position": [2, 2, 4]}],
                           "objects": [{"mesh": "sphere", "material": {"model": "models/m.brdf"}}]})");
    viewer::ViewerOptions options;
    options.saveScene = dir / "saved" / "view.json";
    auto viewer = testing::openViewer((dir / "scene.json").string(), options);
    const io::Image red = viewer->captureFrame();

    // A panel edit of a file's parameter is an edit like any other.
    lighting::Material tuned = viewer->scene().materialOf(0);
    lighting::setModelFileValue(tuned, *tuned.file->indexOf("k"), glm::vec3(2.0f));
    ASSERT_TRUE(viewer->apply(viewer::SetMaterial{0, tuned}));
    EXPECT_EQ(viewer->history().undoCount(), 1u);
    const io::Image brighter = viewer->captureFrame();
    EXPECT_GT(testing::countDifferent(red, brighter), 500u);

    // Saved with another colour: read again, k kept by its name.
    save(file, modelText("0.2 0.8 0.2", lit));
    const io::Image green = viewer->captureFrame();
    EXPECT_TRUE(viewer->error().empty()) << viewer->error();
    const lighting::Material& now = viewer->scene().materialOf(0);
    ASSERT_TRUE(now.file);
    EXPECT_EQ(lighting::modelFileValue(now, *now.file->indexOf("k")), glm::vec3(2.0f));
    EXPECT_EQ(lighting::modelFileValue(now, *now.file->indexOf("rd")), glm::vec3(0.2f, 0.8f, 0.2f))
        << "an unedited parameter takes the file's new default";
    EXPECT_GT(testing::countDifferent(brighter, green), 500u);

    // A GLSL mistake on the file's line 9, then a parameter line's mistake on line 4: each
    // is the file's located line, and the picture stays the last good one.
    save(file, modelText("0.2 0.8 0.2", "    return k * undeclaredThing;"));
    const io::Image broken = viewer->captureFrame();
    EXPECT_NE(viewer->error().find("m.brdf:9:"), std::string::npos) << viewer->error();
    EXPECT_EQ(testing::countDifferent(green, broken, 0), 0u);
    std::string badParameter = modelText("0.2 0.8 0.2", lit);
    badParameter.replace(badParameter.find("float k 0 4 1"), 13, "float k 0 4 9");
    save(file, badParameter);
    const io::Image stillGreen = viewer->captureFrame();
    EXPECT_NE(viewer->error().find("m.brdf:4:"), std::string::npos) << viewer->error();
    EXPECT_EQ(testing::countDifferent(green, stillGreen, 0), 0u);

    // Fixed: the error goes, and undo takes k back without bringing the old text back.
    save(file, modelText("0.2 0.8 0.2", lit));
    viewer->captureFrame();
    EXPECT_TRUE(viewer->error().empty()) << viewer->error();
    ASSERT_TRUE(viewer->apply(viewer::Undo{}));
    const lighting::Material& undone = viewer->scene().materialOf(0);
    EXPECT_EQ(lighting::modelFileValue(undone, *undone.file->indexOf("k")), glm::vec3(1.0f));
    EXPECT_EQ(lighting::modelFileValue(undone, *undone.file->indexOf("rd")),
              glm::vec3(0.2f, 0.8f, 0.2f));

    // Ctrl+S: the model is the file, relative to the saved scene.
    ASSERT_TRUE(viewer->apply(viewer::SaveScene{}));
    viewer->captureFrame();
    const std::string saved = readText(dir / "saved" / "view.json");
    EXPECT_NE(saved.find(R"("model": "../models/m.brdf")"), std::string::npos) << saved;
    EXPECT_TRUE(viewer->error().empty()) << viewer->error();
}

} // namespace
} // namespace shadelab
