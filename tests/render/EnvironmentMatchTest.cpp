// SPDX-License-Identifier: MIT
// The environment light (docs/lighting.md, "Environment light") against the CPU reference,
// which integrates the sky itself by brute force for every pixel (reference/
// EnvironmentIntegrals.h) where the GPU reads the prefiltered maps (render/EnvironmentMaps.h).
// Copper at low and high roughness (both distributions), a rough plastic and Phong, under a
// gradient sky and under the textures scene's cube-map sky; and a scene without the key
// renders byte for byte as it did.

#include <gtest/gtest.h>

#include "GlTestEnvironment.h"
#include "ReferenceCheck.h"
#include "scene/SceneEdits.h"
#include "scene/SceneLoader.h"

namespace shadelab {
namespace {

using testing::expectMatchesReference;

// 96 x 72: the reference integrates 2048 directions three times a pixel.
constexpr scene::ImageSize environmentTestSize{96, 72};

const char* gradientSky =
    R"({"gradient": {"zenith": [0.15, 0.35, 0.85], "horizon": [0.9, 0.85, 0.75], "nadir": [0.25, 0.2, 0.15]}})";
// The textures scene's sky, from the images compiled into the binary.
const char* texturesSky =
    R"({"cubemap": {"px": "textures/sky-px.png", "nx": "textures/sky-nx.png",
                    "py": "textures/sky-py.png", "ny": "textures/sky-ny.png",
                    "pz": "textures/sky-pz.png", "nz": "textures/sky-nz.png"}})";

// One sphere of `material`, seen a little from above so that both the sky and the ground
// half of the sky reflect in it; no lights and no ambient, so only the environment shows.
// From far away through a narrow field of view (11 degrees over 72 pixels, 0.15 a pixel), so
// that the 512-texel faces of the sky behind the sphere are magnified, not minified: the
// reference reads a sky's base level only (TextureSampling.h), where the GPU would blend in
// coarser mipmap levels.
scene::Scene sphereUnder(const std::string& sky, const std::string& material,
                         const std::string& environment = R"({"intensity": 1})") {
    return scene::parseScene(R"({
      "colorSpace": "srgb", "ambient": 0,
      "camera": {"eye": [0, 3.87, 13.76], "target": [0, 0, 0], "fovY": 11},
      "sky": )" + sky + R"(,
      "environmentLight": )" + environment +
                                 R"(,
      "objects": [{"mesh": {"type": "sphere", "slices": 128, "stacks": 64},
                   "material": )" +
                                 material + R"(}]
    })",
                             "environment", "", scene::loader::AssetSource::Embedded);
}

struct EnvironmentCase {
    const char* label;
    const char* material;
};

const EnvironmentCase cases[] = {
    {"copper-ggx-0.25", R"({"model": "cook-torrance", "distribution": "ggx", "rd": 0,
                            "f0": [0.95, 0.64, 0.54], "roughness": 0.25})"},
    {"copper-ggx-0.75", R"({"model": "cook-torrance", "distribution": "ggx", "rd": 0,
                            "f0": [0.95, 0.64, 0.54], "roughness": 0.75})"},
    {"copper-beckmann-0.25", R"({"model": "cook-torrance", "rd": 0, "f0": [0.95, 0.64, 0.54],
                                 "roughness": 0.25})"},
    {"plastic-ggx-0.5", R"({"model": "cook-torrance", "distribution": "ggx",
                            "rd": [0.7, 0.12, 0.08], "f0": 0.04, "roughness": 0.5})"},
    {"phong-h32", R"({"model": "phong", "rd": [0.2, 0.4, 0.6], "rs": 0.5, "h": 32})"},
    // Polished: below the first level, a cube of the material's own (EnvironmentMaps).
    {"copper-ggx-0.1", R"({"model": "cook-torrance", "distribution": "ggx", "rd": 0,
                           "f0": [0.95, 0.64, 0.54], "roughness": 0.1})"},
    // Between two levels: the blend of the two nearest.
    {"copper-ggx-0.375", R"({"model": "cook-torrance", "distribution": "ggx", "rd": 0,
                             "f0": [0.95, 0.64, 0.54], "roughness": 0.375})"},
};

class UnderTheSky : public ::testing::TestWithParam<EnvironmentCase> {};

TEST_P(UnderTheSky, GradientSkyMatchesTheBruteForceReference) {
    scene::Scene scene = sphereUnder(gradientSky, GetParam().material);
    expectMatchesReference(scene, environmentTestSize,
                           std::string("environment gradient ") + GetParam().label);
}

TEST_P(UnderTheSky, TexturesSceneSkyMatchesTheBruteForceReference) {
    scene::Scene scene = sphereUnder(texturesSky, GetParam().material);
    expectMatchesReference(scene, environmentTestSize,
                           std::string("environment cubemap ") + GetParam().label);
}

INSTANTIATE_TEST_SUITE_P(Materials, UnderTheSky, ::testing::ValuesIn(cases), [](const auto& info) {
    std::string name = info.param.label;
    for (char& c : name) {
        c = (c == '-' || c == '.') ? '_' : c;
    }
    return name;
});

// The intensity scales the sky's light and nothing else; 0 leaves only the sky behind.
TEST(EnvironmentLight, IntensityScalesItAndZeroIsDark) {
    scene::Scene half = sphereUnder(gradientSky, cases[3].material, R"({"intensity": 0.5})");
    expectMatchesReference(half, environmentTestSize, "environment intensity 0.5");
    scene::Scene none = sphereUnder(gradientSky, cases[3].material, R"({"intensity": 0})");
    const reference::ReferenceImage where = reference::renderReference(none, environmentTestSize);
    const io::Image dark =
        render::renderOffscreen(testing::sharedRenderer(), none, environmentTestSize);
    for (int y = 0; y < dark.height(); ++y) {
        for (int x = 0; x < dark.width(); ++x) {
            if (where.objectAt(x, y) >= 0) {
                ASSERT_EQ(dark.at(x, y).r, 0) << "at " << x << ", " << y;
            }
        }
    }
}

// Switched off (the viewer's toggle), the scene renders exactly as without the key.
TEST(EnvironmentLight, OffIsTheSceneWithoutIt) {
    scene::Scene with = sphereUnder(gradientSky, cases[0].material);
    with.environmentLight->on = false;
    scene::Scene without = sphereUnder(gradientSky, cases[0].material);
    without.environmentLight.reset();
    const io::Image a =
        render::renderOffscreen(testing::sharedRenderer(), with, environmentTestSize);
    const io::Image b =
        render::renderOffscreen(testing::sharedRenderer(), without, environmentTestSize);
    EXPECT_EQ(a.bytes(), b.bytes());
}

// The maps are made once per sky, not once a frame.
TEST(EnvironmentLight, MapsAreMadeOncePerSky) {
    testing::glContext(); // current before a renderer of its own is made
    render::Renderer renderer;
    scene::Scene scene = sphereUnder(gradientSky, cases[0].material);
    render::renderOffscreen(renderer, scene, {32, 32});
    render::renderOffscreen(renderer, scene, {32, 32});
    EXPECT_EQ(renderer.environmentMaps().builds(), 1);
    scene.sky->zenith = glm::vec3(0.5f);
    render::renderOffscreen(renderer, scene, {32, 32});
    EXPECT_EQ(renderer.environmentMaps().builds(), 2);
}

// A roughness dragged below the first level (the viewer's moving frames turn the exact lobes
// off, viewer/RestingDetail.h): no frame of the drag prefilters a cube, and the frame at rest
// after it makes the one cube of the value it stopped at, and is the picture a renderer that
// never moved draws.
TEST(EnvironmentLight, ARoughnessDragBelowTheFirstLevelPrefiltersNothing) {
    testing::glContext();
    render::Renderer renderer;
    scene::Scene scene = sphereUnder(gradientSky, cases[5].material); // GGX at 0.1
    render::renderOffscreen(renderer, scene, {32, 32});
    EXPECT_EQ(renderer.environmentMaps().builds(), 1);
    render::RendererOptions moving = renderer.options();
    moving.exactEnvironmentLobes = false;
    renderer.setOptions(moving);
    for (float roughness = 0.05f; roughness < 0.25f; roughness += 0.02f) {
        scene::ownSurface(scene, 0).params.roughness = roughness;
        render::renderOffscreen(renderer, scene, {32, 32});
    }
    EXPECT_EQ(renderer.environmentMaps().builds(), 1) << "a moving frame prefiltered a cube";
    moving.exactEnvironmentLobes = true;
    renderer.setOptions(moving);
    scene::ownSurface(scene, 0).params.roughness = 0.15f;
    const io::Image resting = render::renderOffscreen(renderer, scene, environmentTestSize);
    EXPECT_EQ(renderer.environmentMaps().builds(), 2) << "the resting frame makes its lobe's cube";
    render::Renderer fresh;
    EXPECT_EQ(resting.bytes(), render::renderOffscreen(fresh, scene, environmentTestSize).bytes());
}

} // namespace
} // namespace shadelab
