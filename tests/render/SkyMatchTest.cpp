// SPDX-License-Identifier: MIT
// The sky against the CPU reference (ReferenceCheck.h compares the open sky too): a
// gradient, a cube map and a dome; and the sky stays put when the camera only translates.

#include <cmath>

#include <gtest/gtest.h>

#include "GlTestEnvironment.h"
#include "ReferenceCheck.h"
#include "TestAssets.h"
#include "scene/SceneLoader.h"

namespace shadelab {
namespace {

using testing::expectMatchesReference;
using testing::referenceTestSize;

// One face of a test cube map: a gradient from `a` (left) to `b` (right), darker towards its
// bottom, so a face that is swapped, mirrored or turned upside down looks different. 8 x 8
// texels: magnified at any view of ours, as the reference's bilinear lookup requires.
io::Image face(io::Rgba a, io::Rgba b) {
    io::Image image(8, 8);
    for (int y = 0; y < 8; ++y) {
        for (int x = 0; x < 8; ++x) {
            const auto mix = [&](std::uint8_t p, std::uint8_t q) {
                const double t = x / 7.0, shade = 1.0 - 0.6 * y / 7.0;
                return static_cast<std::uint8_t>(std::lround(shade * ((1 - t) * p + t * q)));
            };
            image.set(x, y, {mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b), 255});
        }
    }
    return image;
}

void writeCubeFaces() {
    testing::writeAsset("px.png", face({255, 0, 0, 255}, {255, 255, 0, 255}));
    testing::writeAsset("nx.png", face({0, 255, 255, 255}, {0, 0, 255, 255}));
    testing::writeAsset("py.png", face({255, 255, 255, 255}, {128, 128, 255, 255}));
    testing::writeAsset("ny.png", face({60, 40, 20, 255}, {120, 90, 40, 255}));
    testing::writeAsset("pz.png", face({0, 255, 0, 255}, {255, 0, 255, 255}));
    testing::writeAsset("nz.png", face({255, 128, 0, 255}, {128, 0, 255, 255}));
}

scene::Scene skyScene(const std::string& sky, const std::string& eye, const std::string& target) {
    return scene::parseScene(R"({
      "camera": {"eye": )" + eye +
                                 R"(, "target": )" + target + R"(, "fovY": 75},
      "lights": [{"type": "directional", "direction": [-1, -2, -1]}],
      "sky": )" + sky + R"(,
      "objects": [{"mesh": "sphere", "material": {"model": "lambert"}}]
    })",
                             "sky", testing::assetDirectory());
}

const char* gradient =
    R"({"gradient": {"zenith": [0.1, 0.3, 0.8], "horizon": [0.8, 0.85, 0.9], "nadir": [0.3, 0.2, 0.1]}})";
const char* cubemap = R"({"cubemap": {"px": "px.png", "nx": "nx.png", "py": "py.png",
                                      "ny": "ny.png", "pz": "pz.png", "nz": "nz.png"}})";
const char* dome = R"({"dome": {"file": "dome.png"}})";

class EverySky : public ::testing::TestWithParam<const char*> {
protected:
    static void SetUpTestSuite() {
        writeCubeFaces();
        io::Image equirect(16, 8);
        for (int y = 0; y < 8; ++y) {
            for (int x = 0; x < 16; ++x) {
                equirect.set(x, y,
                             {static_cast<std::uint8_t>(x * 16),
                              static_cast<std::uint8_t>(255 - y * 30),
                              static_cast<std::uint8_t>((x + y) % 2 * 120), 255});
            }
        }
        testing::writeAsset("dome.png", equirect);
    }
};

// Three views each, one looking up and across a cube edge, one down, one at the horizon.
TEST_P(EverySky, MatchesTheReference) {
    const char* views[][2] = {{"[2.8, -0.7, 2.1]", "[0, 0.5, 0]"},
                              {"[-2.1, 2.1, -1.4]", "[0, -0.5, 0]"},
                              {"[0, 0, 3.5]", "[0, 0, 0]"}};
    for (const auto& view : views) {
        scene::Scene scene = skyScene(GetParam(), view[0], view[1]);
        expectMatchesReference(scene, referenceTestSize,
                               std::string("sky ") + scene::skyKindName(scene.sky->kind) +
                                   " from " + view[0]);
    }
}

INSTANTIATE_TEST_SUITE_P(Kinds, EverySky, ::testing::Values(gradient, cubemap, dome));

// The sky lies at infinity: moving the camera without turning it leaves every open-sky
// pixel exactly as it was, while the sphere in front moves.
TEST(Sky, DoesNotMoveWhenTheCameraTranslates) {
    writeCubeFaces();
    scene::Scene scene = skyScene(cubemap, "[0, 0, 5]", "[0, 0, 0]");
    const io::Image before =
        render::renderOffscreen(testing::sharedRenderer(), scene, referenceTestSize);
    const reference::ReferenceImage where = reference::renderReference(scene, referenceTestSize);
    scene.camera.lookAt({1.5f, 0.8f, 5.0f}, {1.5f, 0.8f, 0.0f});
    const io::Image after =
        render::renderOffscreen(testing::sharedRenderer(), scene, referenceTestSize);
    const reference::ReferenceImage whereAfter =
        reference::renderReference(scene, referenceTestSize);
    std::size_t compared = 0, equal = 0;
    for (int y = 0; y < before.height(); ++y) {
        for (int x = 0; x < before.width(); ++x) {
            if (where.objectAt(x, y) >= 0 || whereAfter.objectAt(x, y) >= 0) {
                continue;
            }
            ++compared;
            equal += before.at(x, y) == after.at(x, y) ? 1 : 0;
        }
    }
    EXPECT_GT(compared, 5000u);
    EXPECT_EQ(equal, compared) << "the sky moved with the camera";
    EXPECT_NE(before.bytes(), after.bytes()) << "the sphere should have moved";
}

// It turns with the camera: a turn changes the sky.
TEST(Sky, TurnsWithTheCamera) {
    writeCubeFaces();
    scene::Scene scene = skyScene(cubemap, "[0, 0, 5]", "[0, 0, 0]");
    const io::Image before =
        render::renderOffscreen(testing::sharedRenderer(), scene, referenceTestSize);
    scene.camera.lookAt({0.0f, 0.0f, 5.0f}, {3.0f, 0.0f, 0.0f});
    const io::Image after =
        render::renderOffscreen(testing::sharedRenderer(), scene, referenceTestSize);
    EXPECT_NE(before.at(5, 5), after.at(5, 5));
}

} // namespace
} // namespace shadelab
