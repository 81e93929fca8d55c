// SPDX-License-Identifier: MIT
// Every picture shadelab shows stays what it was: each built-in scene, compare grids, sweeps
// and the pitfalls, rendered at 160x90 by the binary and compared pixel for pixel with the
// images committed in tests/goldens/. A refactor must keep them byte-identical; a change that
// alters a picture on purpose regenerates the goldens it changes, in the same commit:
//     SHADELAB_UPDATE_GOLDENS=1 build/tests/cli/golden_tests
// (SHADELAB_TEST_BINARY=path/to/shadelab runs them against another build's binary.)
// and says why in the commit message.

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "RunShadelab.h"
#include "io/PngFile.h"
#include "scene/SceneLoader.h"

namespace shadelab::testing {
namespace {

namespace fs = std::filesystem;

const fs::path goldenDir = SHADELAB_GOLDEN_DIR;

bool updating() {
    const char* value = std::getenv("SHADELAB_UPDATE_GOLDENS");
    return value != nullptr && std::string(value) == "1";
}

// Compares `actual` with the golden of the same name: every pixel equal, or a failure that
// says how many differ and by how much.
void expectGolden(const fs::path& actual, const std::string& golden) {
    const fs::path expected = goldenDir / golden;
    if (updating()) {
        fs::create_directories(expected.parent_path());
        fs::copy_file(actual, expected, fs::copy_options::overwrite_existing);
        return;
    }
    ASSERT_TRUE(fs::exists(expected)) << expected << " is missing; run with "
                                      << "SHADELAB_UPDATE_GOLDENS=1 to write it";
    const io::Image a = io::readPng(actual);
    const io::Image e = io::readPng(expected);
    ASSERT_EQ(a.width(), e.width()) << golden;
    ASSERT_EQ(a.height(), e.height()) << golden;
    int differing = 0, largest = 0;
    for (std::size_t i = 0; i < a.bytes().size(); i += 4) {
        int pixel = 0;
        for (std::size_t c = 0; c < 4; ++c) {
            pixel = std::max(pixel, std::abs(int(a.bytes()[i + c]) - int(e.bytes()[i + c])));
        }
        differing += pixel > 0 ? 1 : 0;
        largest = std::max(largest, pixel);
    }
    EXPECT_EQ(differing, 0) << golden << ": " << differing << " pixels differ, by up to " << largest
                            << "/255";
}

std::vector<std::string> builtinNames() {
    std::vector<std::string> names;
    for (const scene::BuiltinScene& builtin : scene::builtinScenes()) {
        names.emplace_back(builtin.name);
    }
    return names;
}

class BuiltinSceneGolden : public ::testing::TestWithParam<std::string> {};

TEST_P(BuiltinSceneGolden, RendersAsBefore) {
    Sandbox sandbox;
    const std::string name = GetParam();
    const RunResult r = sandbox.run({"render", name, "--size", "160x90", "-o", "out.png"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    expectGolden(sandbox.dir() / "out.png", "scenes/" + name + ".png");
}

INSTANTIATE_TEST_SUITE_P(Every, BuiltinSceneGolden, ::testing::ValuesIn(builtinNames()),
                         [](const auto& info) {
                             std::string id = info.param;
                             std::replace(id.begin(), id.end(), '-', '_');
                             return id;
                         });

struct FigureCase {
    std::string golden;
    std::vector<std::string> args;
};

class FigureGolden : public ::testing::TestWithParam<FigureCase> {};

TEST_P(FigureGolden, DrawsAsBefore) {
    Sandbox sandbox;
    std::vector<std::string> args = GetParam().args;
    args.insert(args.end(), {"--size", "160x90", "--samples", "1", "-o", "out.png"});
    const RunResult r = sandbox.run(args);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    expectGolden(sandbox.dir() / "out.png", "figures/" + GetParam().golden + ".png");
}

INSTANTIATE_TEST_SUITE_P(
    Slides, FigureGolden,
    ::testing::Values(FigureCase{"compare", {"compare"}}, // each model's preset, the default
                      FigureCase{"compare-raw-defaults", {"compare", "--no-preset"}},
                      FigureCase{"compare-four-spheres-presets",
                                 {"compare", "four-spheres", "--preset", "--labels", "params"}},
                      FigureCase{
                          "sweep-phong-h",
                          {"sweep", "--model", "phong", "--param", "h", "--values", "1,8,64"}},
                      FigureCase{"sweep-cook-torrance-roughness",
                                 {"sweep", "--model", "cook-torrance", "--param", "roughness",
                                  "--values", "0.1,0.3,0.6", "--distribution", "ggx"}},
                      FigureCase{"sweep-strauss-metalness",
                                 {"sweep", "--model", "strauss", "--preset", "--param", "metalness",
                                  "--values", "0,1", "--theme", "light"}},
                      FigureCase{"sweep-ward-alphaX",
                                 {"sweep", "--model", "ward", "--param", "alphaX", "--values",
                                  "0.05,0.4", "--shading", "gouraud"}}),
    [](const auto& info) {
        std::string id = info.param.golden;
        std::replace(id.begin(), id.end(), '-', '_');
        return id;
    });

TEST(PitfallsGolden, EveryPanelDrawsAsBefore) {
    Sandbox sandbox;
    const RunResult r =
        sandbox.run({"pitfalls", "--size", "160x90", "--samples", "1", "-o", "pitfalls"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    int panels = 0;
    for (const auto& entry : fs::directory_iterator(sandbox.dir() / "pitfalls")) {
        if (entry.path().extension() == ".png") {
            expectGolden(entry.path(), "pitfalls/" + entry.path().filename().string());
            ++panels;
        }
    }
    EXPECT_GE(panels, 7) << "the pitfalls (a)-(g)";
}

} // namespace
} // namespace shadelab::testing
