// SPDX-License-Identifier: MIT
// A scene saved with Ctrl+S needs nothing but the binary (docs/viewer.md, "Saving"): a built-in
// scene's images are written as "builtin:" names, never as paths into the source or build
// tree, and a copy of the binary in an empty folder renders the saved file as the window
// showed it.

#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iterator>

#include <gtest/gtest.h>

#include "ViewerTestSupport.h"
#include "io/PngFile.h"

namespace shadelab {
namespace {

std::string slurp(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The largest channel difference, and how many pixels differ by more than 2/255.
std::pair<int, std::size_t> difference(const io::Image& a, const io::Image& b) {
    int largest = 0;
    std::size_t different = 0;
    for (int y = 0; y < a.height(); ++y) {
        for (int x = 0; x < a.width(); ++x) {
            const io::Rgba p = a.at(x, y), q = b.at(x, y);
            const int d = std::max({std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b)});
            largest = std::max(largest, d);
            different += d > 2 ? 1 : 0;
        }
    }
    return {largest, different};
}

void expectSavedSceneRendersAnywhere(const std::string& sceneName) {
    const std::filesystem::path dir = testing::scratchDirectory("saved-" + sceneName);
    testing::writeText(dir / "save.txt", "0 key CTRL down\n0 key S down\n0 key S up\n"
                                         "0 key CTRL up\n");
    const testing::ProcessResult viewed = testing::runShadelab(
        "view " + sceneName + " --size 160x120 --samples 1 --frames 1 --input '" +
        (dir / "save.txt").string() + "' --save '" + (dir / "saved.json").string() +
        "' --screenshot '" + (dir / "window.png").string() + "'");
    ASSERT_EQ(viewed.exitCode, 0) << viewed.err;
    const std::string saved = slurp(dir / "saved.json");
    ASSERT_FALSE(saved.empty());
    const std::string sourceTree = std::filesystem::path(SHADELAB_SOURCE_SCENE_DIR).parent_path();
    const std::string buildTree = std::filesystem::path(SHADELAB_BINARY).parent_path();
    EXPECT_EQ(saved.find(sourceTree), std::string::npos) << "names the source tree:\n" << saved;
    EXPECT_EQ(saved.find(buildTree), std::string::npos) << "names the build tree:\n" << saved;

    // A copy of the binary alone in one folder, the saved scene alone in another.
    std::filesystem::create_directories(dir / "bin");
    std::filesystem::create_directories(dir / "elsewhere");
    std::filesystem::copy_file(SHADELAB_BINARY, dir / "bin" / "shadelab");
    std::filesystem::copy_file(dir / "saved.json", dir / "elsewhere" / "scene.json");
    const std::string command = "cd '" + (dir / "elsewhere").string() +
                                "' && ../bin/shadelab render scene.json -o out.png 2>err.txt";
    const int status = std::system(command.c_str());
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0)
        << slurp(dir / "elsewhere" / "err.txt");
    const io::Image window = io::readPng(dir / "window.png");
    const io::Image rendered = io::readPng(dir / "elsewhere" / "out.png");
    ASSERT_EQ(rendered.width(), window.width());
    ASSERT_EQ(rendered.height(), window.height());
    const auto [largest, different] = difference(window, rendered);
    std::printf("[ measured ] %s saved and rendered elsewhere: %zu pixels differ by more than "
                "2/255 from the window, at most %d/255\n",
                sceneName.c_str(), different, largest);
    EXPECT_LE(different, 8u) << sceneName;
}

TEST(ViewerGlSavedScene, TexturesRendersFromACopyOfTheBinaryAlone) {
    expectSavedSceneRendersAnywhere("textures");
}

TEST(ViewerGlSavedScene, FourSpheresRendersFromACopyOfTheBinaryAlone) {
    expectSavedSceneRendersAnywhere("four-spheres");
}

TEST(ViewerGlSavedScene, ATexturedBuiltinSceneSavesBuiltinNames) {
    const std::filesystem::path dir = testing::scratchDirectory("saved-names");
    testing::writeText(dir / "save.txt", "0 key CTRL down\n0 key S down\n0 key CTRL up\n");
    ASSERT_EQ(testing::runShadelab("view textures --size 64x48 --frames 1 --input '" +
                                   (dir / "save.txt").string() + "' --save '" +
                                   (dir / "s.json").string() + "'")
                  .exitCode,
              0);
    EXPECT_NE(slurp(dir / "s.json").find("\"builtin:textures/"), std::string::npos);
}

} // namespace
} // namespace shadelab
