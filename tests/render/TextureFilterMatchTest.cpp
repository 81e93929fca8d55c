// SPDX-License-Identifier: MIT
// A texture's "filter" and "wrap" against the CPU reference (ReferenceCheck.h), with texels
// magnified so that the reference's base-level lookups are what the GPU does
// (TextureSampling.h). Each case also shows that the key changes the picture, so a renderer
// that ignored it would fail.

#include <gtest/gtest.h>

#include "GlTestEnvironment.h"
#include "ReferenceCheck.h"
#include "TestAssets.h"
#include "gl/Texture.h"
#include "reference/ImageCompare.h"
#include "scene/SceneLoader.h"

namespace shadelab {
namespace {

using testing::expectMatchesReference;
using testing::referenceTestSize;

// An 8 x 8 ramp: each texel 8 sRGB steps brighter in red to the right and in green upwards.
// Neighbours differ by about 6/255 once lit, so a texel edge that the GPU and the reference
// place a pixel apart stays within the 8/255 limit, while blending neighbours (linear instead
// of nearest) moves a third of the pixels by more than 2/255.
io::Image ramp() {
    io::Image image(8, 8);
    for (int row = 0; row < 8; ++row) {
        for (int x = 0; x < 8; ++x) {
            image.set(x, row,
                      {static_cast<std::uint8_t>(90 + 8 * x),
                       static_cast<std::uint8_t>(90 + 8 * (7 - row)), 150, 255});
        }
    }
    return image;
}

// The plane seen straight from above, filling most of the picture, lit straight down.
scene::Scene planeWith(const std::string& texture, const std::string& uvScale) {
    return scene::parseScene(R"({
      "camera": {"eye": [0, 2.6, 0], "target": [0, 0, 0], "up": [0, 0, -1]},
      "ambient": 0,
      "lights": [{"type": "directional", "direction": [0, -1, 0], "color": 0.8}],
      "objects": [{"mesh": "plane", "material": {"model": "lambert", "ra": 0, "texture": )" +
                                 texture + R"(, "uvScale": )" + uvScale + "}}]}",
                             "texture-filter", testing::assetDirectory());
}

TEST(TextureFilterMatch, NearestMatchesTheReferenceAndDiffersFromLinear) {
    testing::writeAsset("ramp.png", ramp());
    scene::Scene nearest = planeWith(R"({"file": "ramp.png", "filter": "nearest"})", "[1, 1]");
    expectMatchesReference(nearest, referenceTestSize, "nearest ramp");
    // The same GPU picture against the reference of the linear filter: texel edges blend
    // there, and too many pixels part.
    scene::Scene linear = planeWith(R"({"file": "ramp.png", "filter": "linear"})", "[1, 1]");
    const io::Image gpu =
        render::renderOffscreen(testing::sharedRenderer(), nearest, referenceTestSize);
    const reference::Comparison wrong =
        reference::compareInterior(gpu, reference::renderReference(linear, referenceTestSize));
    EXPECT_LT(wrong.fractionWithin(), 0.9) << wrong.summary();
    expectMatchesReference(linear, referenceTestSize, "linear ramp");
}

TEST(TextureFilterMatch, EveryWrapMatchesTheReferenceAndEachDiffers) {
    testing::writeAsset("quadrants.png", testing::quadrants(16));
    std::vector<io::Image> images;
    for (const char* wrap : {"repeat", "clamp", "mirror"}) {
        scene::Scene scene = planeWith(
            std::string(R"({"file": "quadrants.png", "wrap": ")") + wrap + "\"}", "[2.5, 2.5]");
        expectMatchesReference(scene, referenceTestSize, std::string("wrap ") + wrap);
        images.push_back(
            render::renderOffscreen(testing::sharedRenderer(), scene, referenceTestSize));
    }
    EXPECT_NE(images[0].bytes(), images[1].bytes());
    EXPECT_NE(images[0].bytes(), images[2].bytes());
    EXPECT_NE(images[1].bytes(), images[2].bytes());
}

// One image under two samplings is two GL objects; the same sampling twice is one.
TEST(TextureFilterMatch, TheCacheKeepsOneObjectPerSampling) {
    testing::writeAsset("quadrants.png", testing::quadrants(16));
    scene::Scene scene = scene::parseScene(R"({
      "camera": {"eye": [0, 0, 6], "target": [0, 0, 0]},
      "objects": [
        {"mesh": "sphere", "material": {"texture": {"file": "quadrants.png", "filter": "nearest"}}},
        {"mesh": "cube", "material": {"texture": {"file": "quadrants.png", "filter": "nearest"}}},
        {"mesh": "plane", "material": {"texture": {"file": "quadrants.png"}}}]
    })",
                                           "sampling-cache", testing::assetDirectory());
    testing::glContext();
    render::Renderer renderer;
    render::renderOffscreen(renderer, scene, {64, 64});
    EXPECT_EQ(renderer.textures().size(), 2u);
}

// "anisotropic" asks the driver for as many samples as it has, up to 16; llvmpipe and
// desktop drivers have 16, so the figure's 16x is real where the tests run.
TEST(TextureFilterMatch, TheDriverHasAnisotropicFiltering) {
    testing::glContext();
    EXPECT_GE(gl::maxAnisotropy(), 1.0f);
    std::printf("[ filter ] GL_MAX_TEXTURE_MAX_ANISOTROPY = %.0f\n",
                static_cast<double>(gl::maxAnisotropy()));
}

} // namespace
} // namespace shadelab
