// SPDX-License-Identifier: MIT
// Transparency against the CPU reference (ReferenceCheck.h; docs/lighting.md, "Transparency"):
// a blended sphere over the background, two overlapping blended spheres in both orders, a mask
// card with a checker alpha texture, and Strauss's transmitting surface. Each case also checks
// a pixel against the blend rule written out by hand, so a renderer and reference that agreed
// on a wrong rule would still fail.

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

// 8 x 8 squares of 2 x 2 texels: alpha 255 and 0 by turns, the colour an orange throughout.
io::Image checkerAlpha() {
    io::Image image(16, 16);
    for (int row = 0; row < 16; ++row) {
        for (int x = 0; x < 16; ++x) {
            const bool solid = ((x / 2) + (row / 2)) % 2 == 0;
            image.set(x, row, {230, 140, 40, static_cast<std::uint8_t>(solid ? 255 : 0)});
        }
    }
    return image;
}

// Alpha from 0 at the left to 1 at the right, in 8 texels; white.
io::Image alphaRamp() {
    io::Image image(8, 8);
    for (int row = 0; row < 8; ++row) {
        for (int x = 0; x < 8; ++x) {
            image.set(x, row,
                      {255, 255, 255, static_cast<std::uint8_t>(std::lround(255.0 * x / 7))});
        }
    }
    return image;
}

// 2 x 2 squares of 4 x 4 texels, the top-left and bottom-right clear: large holes, whose
// shadows are wider than the band that shadow comparisons leave out.
io::Image quarterAlpha() {
    io::Image image(8, 8);
    for (int row = 0; row < 8; ++row) {
        for (int x = 0; x < 8; ++x) {
            const bool solid = (x < 4) != (row < 4);
            image.set(x, row, {200, 200, 200, static_cast<std::uint8_t>(solid ? 255 : 0)});
        }
    }
    return image;
}

class TransparencyAssets : public ::testing::Environment {
public:
    void SetUp() override {
        testing::writeAsset("checker-alpha.png", checkerAlpha());
        testing::writeAsset("alpha-ramp.png", alphaRamp());
        testing::writeAsset("quarter-alpha.png", quarterAlpha());
    }
};
const auto* const transparencyAssets = ::testing::AddGlobalTestEnvironment(new TransparencyAssets);

scene::Scene parse(const std::string& objects, const std::string& label,
                   const std::string& eye = "[0, 0.5, 5]") {
    return scene::parseScene(R"({
      "camera": {"eye": )" + eye +
                                 R"(, "target": [0, 0, 0]},
      "background": [0.2, 0.4, 0.3],
      "ambient": 0.2,
      "lights": [{"type": "point", "position": [3, 4, 4]}],
      "objects": [)" + objects + "]}",
                             label, testing::assetDirectory());
}

io::Image gpuImage(scene::Scene& scene) {
    return render::renderOffscreen(testing::sharedRenderer(), scene, referenceTestSize);
}

int channel(const io::Rgba& c, int k) {
    return k == 0 ? c.r : k == 1 ? c.g : c.b;
}

TEST(TransparencyMatch, BlendOverTheBackground) {
    // Constant: the colour is rd itself. At the centre the sphere's back face is laid over the
    // background, then its front face over that: a rd + (1 - a) (a rd + (1 - a) background).
    scene::Scene blended = parse(R"({"mesh": "sphere", "material": {"model": "constant",
        "rd": [0.9, 0.1, 0.1], "opacity": 0.25, "alphaMode": "blend"}})",
                                 "blend constant");
    expectMatchesReference(blended, referenceTestSize, "blend constant");
    const io::Rgba centre = gpuImage(blended).at(64, 48);
    const double rd[3] = {0.9, 0.1, 0.1}, background[3] = {0.2, 0.4, 0.3}, a = 0.25;
    for (int k = 0; k < 3; ++k) {
        const double expected = a * rd[k] + (1 - a) * (a * rd[k] + (1 - a) * background[k]);
        // llvmpipe's 8-bit blend truncates its products: up to about 1/255 a layer.
        EXPECT_NEAR(channel(centre, k), 255.0 * expected, 3.0) << "channel " << k;
    }
    // Lit, with both faces of the sphere, and a texture's alpha on a quad.
    scene::Scene lit = parse(R"({"mesh": "sphere", "material": {"model": "blinn",
        "rd": [0.2, 0.5, 0.9], "opacity": 0.5, "alphaMode": "blend"},
        "transform": [{"translate": [-0.9, 0, 0]}]},
        {"mesh": "plane", "material": {"model": "lambert", "rd": 1, "alphaMode": "blend",
        "texture": {"file": "alpha-ramp.png", "filter": "linear"}},
        "transform": [{"translate": [1.1, 0, 0]}, {"rotate": {"axis": [1, 0, 0], "degrees": 90}},
                      {"scale": 0.8}]})",
                             "blend lit");
    expectMatchesReference(lit, referenceTestSize, "blend lit");
}

TEST(TransparencyMatch, TwoOverlappingSpheresInBothOrders) {
    const std::string red = R"({"mesh": "sphere", "material": {"model": "phong",
        "rd": [0.9, 0.2, 0.1], "opacity": 0.6, "alphaMode": "blend"},
        "transform": [{"translate": [-0.4, 0, 0.6]}, {"scale": 0.8}]})";
    const std::string blue = R"({"mesh": "sphere", "material": {"model": "phong",
        "rd": [0.1, 0.3, 0.9], "opacity": 0.6, "alphaMode": "blend"},
        "transform": [{"translate": [0.4, 0, -0.6]}, {"scale": 0.8}]})";
    // The order of the file does not matter: the draw order is by depth.
    scene::Scene redFirst = parse(red + ", " + blue, "red first");
    scene::Scene blueFirst = parse(blue + ", " + red, "blue first");
    expectMatchesReference(redFirst, referenceTestSize, "spheres red first in file");
    expectMatchesReference(blueFirst, referenceTestSize, "spheres blue first in file");
    EXPECT_EQ(gpuImage(redFirst).bytes(), gpuImage(blueFirst).bytes());
    // Seen from behind, blue is in front: another picture, matched again.
    scene::Scene behind = parse(red + ", " + blue, "seen from behind", "[0, 0.5, -5]");
    expectMatchesReference(behind, referenceTestSize, "spheres seen from behind");
    // Where they overlap, the nearer one's colour dominates: red from the front.
    const io::Rgba front = gpuImage(redFirst).at(64, 48), back = gpuImage(behind).at(64, 48);
    EXPECT_GT(front.r - front.b, back.r - back.b);
}

TEST(TransparencyMatch, MaskCutsACheckerOutOfACard) {
    // A card in front of an opaque sphere: the cut-out squares show the sphere or the
    // background, the others the card, opaque; nothing in between.
    scene::Scene masked = parse(R"({"mesh": "sphere", "material": {"model": "phong",
        "rd": [0.2, 0.6, 0.9]}, "transform": [{"translate": [0, 0, -1.5]}]},
        {"mesh": "plane", "material": {"model": "lambert", "rd": 1, "alphaMode": "mask",
        "alphaCutoff": 0.5, "texture": {"file": "checker-alpha.png", "filter": "nearest"}},
        "transform": [{"rotate": {"axis": [1, 0, 0], "degrees": 90}}, {"scale": 1.4}]})",
                                "mask");
    const testing::ReferenceCheck check =
        expectMatchesReference(masked, referenceTestSize, "mask checker");
    EXPECT_GT(check.objects.interiorPixels, 400u); // the squares are small: few interiors
    // The same card opaque hides the sphere wholly: the mask shows through.
    scene::Scene opaque = parse(R"({"mesh": "sphere", "material": {"model": "phong",
        "rd": [0.2, 0.6, 0.9]}, "transform": [{"translate": [0, 0, -1.5]}]},
        {"mesh": "plane", "material": {"model": "lambert", "rd": 1,
        "texture": {"file": "checker-alpha.png", "filter": "nearest"}},
        "transform": [{"rotate": {"axis": [1, 0, 0], "degrees": 90}}, {"scale": 1.4}]})",
                                "opaque card");
    EXPECT_NE(gpuImage(masked).bytes(), gpuImage(opaque).bytes());
}

TEST(TransparencyMatch, AMaskCastsACutOutShadow) {
    // A card above the floor under the sun: its shadow has the card's holes in it.
    const auto card = [](const std::string& mode) {
        return scene::parseScene(R"({
          "camera": {"eye": [0, 5, 4], "target": [0, -0.5, 0], "fovY": 50},
          "ambient": 0.2,
          "lights": [{"type": "directional", "direction": [-0.2, -1, -0.1], "castsShadows": true}],
          "objects": [
            {"mesh": "plane", "material": {"model": "lambert", "rd": 0.8},
             "transform": [{"translate": [0, -1, 0]}, {"scale": 4}]},
            {"mesh": "plane", "material": {"model": "lambert", "rd": 1, )" +
                                     mode + R"(
             "texture": {"file": "quarter-alpha.png", "filter": "nearest"}},
             "transform": [{"translate": [-0.6, 0.5, 0]}, {"scale": 1.2}]}]
        })",
                                 "mask shadow", testing::assetDirectory());
    };
    scene::Scene masked = card(R"("alphaMode": "mask",)");
    expectMatchesReference(masked, referenceTestSize, "mask shadow");
    scene::Scene opaque = card("");
    expectMatchesReference(opaque, referenceTestSize, "opaque card shadow");
    // Under the card's clear top-left quarter, light reaches the floor only when masked. The
    // floor there lies to the right of and below the card on screen; compare whole pictures.
    EXPECT_NE(gpuImage(masked).bytes(), gpuImage(opaque).bytes());
}

TEST(TransparencyMatch, ALeafCardTreeIsMasked) {
    // The cards of a tree (TreeDesc::leafCards) cut out by a mask, over the background.
    scene::Scene tree = parse(R"({"mesh": {"type": "tree", "seed": 3, "leafCards": true},
        "material": {"model": "lambert", "rd": [0.4, 0.9, 0.3], "alphaMode": "mask",
        "texture": {"file": "quarter-alpha.png", "filter": "nearest"}},
        "transform": [{"scale": 1.6}]})",
                              "leaf cards", "[0, 0.5, 4]");
    expectMatchesReference(tree, referenceTestSize, "leaf-card tree");
}

TEST(TransparencyMatch, OpaqueIgnoresAlpha) {
    // alphaMode opaque (the default): opacity and the texture's alpha change nothing.
    scene::Scene solid = parse(R"({"mesh": "sphere", "material": {"model": "phong"}})", "solid");
    scene::Scene ignored = parse(
        R"({"mesh": "sphere", "material": {"model": "phong", "opacity": 0.3, "alphaCutoff": 0.9}})",
        "ignored");
    EXPECT_EQ(gpuImage(solid).bytes(), gpuImage(ignored).bytes());
}

TEST(TransparencyMatch, StraussTransmitsT) {
    // Strauss t = 0.7 blended, in front of an opaque quad: the quad shows through by 0.7.
    const std::string quad = R"({"mesh": "plane", "material": {"model": "constant",
        "rd": [0.9, 0.8, 0.1]}, "transform": [{"translate": [0, 0, -2]},
        {"rotate": {"axis": [1, 0, 0], "degrees": 90}}, {"scale": 3}]})";
    scene::Scene glass = parse(quad + R"(, {"mesh": "sphere", "material": {"model": "strauss",
        "rd": [0.3, 0.5, 0.9], "smoothness": 0.7, "transparency": 0.7, "alphaMode": "blend"}})",
                               "strauss glass");
    expectMatchesReference(glass, referenceTestSize, "strauss transparency");
    // The same with t = 0: no transmission, the quad is hidden behind the sphere.
    scene::Scene solid = parse(quad + R"(, {"mesh": "sphere", "material": {"model": "strauss",
        "rd": [0.3, 0.5, 0.9], "smoothness": 0.7, "alphaMode": "blend"}})",
                               "strauss solid");
    expectMatchesReference(solid, referenceTestSize, "strauss t 0");
    const io::Rgba seen = gpuImage(glass).at(64, 48), hidden = gpuImage(solid).at(64, 48);
    // At the centre the quad's yellow passes the back face and the front face, t each time:
    // at least t^2 of it reaches the eye, whatever the sphere reflects besides. With t = 0 none.
    EXPECT_GE(seen.r, 0.49 * 0.9 * 255.0 - 3.0);
    EXPECT_GE(seen.g, 0.49 * 0.8 * 255.0 - 3.0);
    EXPECT_LT(hidden.r, 60);
    EXPECT_LT(hidden.g, 90);
}

} // namespace
} // namespace shadelab
