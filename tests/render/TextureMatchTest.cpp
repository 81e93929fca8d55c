// SPDX-License-Identifier: MIT
// Textures against the CPU reference (ReferenceCheck.h) in every shading mode, on each mesh's
// uv mapping, and the orientation of the picture on the plane and the sphere: a flipped or
// mirrored image moves a quadrant's colour, which these tests see.

#include <fstream>

#include <gtest/gtest.h>

#include "GlTestEnvironment.h"
#include "ReferenceCheck.h"
#include "TestAssets.h"
#include "scene/SceneLoader.h"

namespace shadelab {
namespace {

using testing::expectMatchesReference;
using testing::referenceTestSize;

scene::Scene parseWithAssets(const std::string& json, const std::string& label) {
    return scene::parseScene(json, label, testing::assetDirectory());
}

// A checker of 6 x 3 squares, 2 texels each (a 12 x 6 image): every texel covers several
// pixels, so the GPU magnifies it, as the reference's bilinear lookup at the base level
// requires (TextureSampling.h). The procedural checker has 8 texels a square, which some of
// these views would minify.
const char* coarseChecker = R"({"file": "coarse-checker.png"})";

scene::CheckerDesc coarseCheckerDesc(int texelsPerSquare) {
    scene::CheckerDesc desc;
    desc.squares = {6, 3};
    desc.colors = {glm::vec3(1.0f, 0.9f, 0.2f), glm::vec3(0.2f, 0.3f, 1.0f)};
    desc.texelsPerSquare = texelsPerSquare;
    return desc;
}

class WithCoarseChecker : public ::testing::Environment {
public:
    void SetUp() override {
        testing::writeAsset("coarse-checker.png", scene::makeChecker(coarseCheckerDesc(2))->image);
    }
};
const auto* const coarseCheckerFile = ::testing::AddGlobalTestEnvironment(new WithCoarseChecker);

class TexturedEveryShading : public ::testing::TestWithParam<const char*> {};

// The sphere and the cube are seen from their side and the floor from high above: that way
// every texel covers a pixel or more. (Seen from above, the sphere's pole, where u's texels
// crowd together, would be minified, and so would a floor at a grazing angle.)
TEST_P(TexturedEveryShading, SphereCubeAndPlaneMatchTheReference) {
    const std::string lights = R"(
          "ambient": 0.3,
          "lights": [{"type": "point", "position": [3, 4, 4]},
                     {"type": "spot", "position": [-2, 3, 2], "direction": [1, -1.2, -1],
                      "innerDegrees": 10, "outerDegrees": 30, "color": 0.6}],)";
    for (const char* model : {"lambert", "phong", "strauss", "ward"}) {
        const std::string material = std::string(R"({"model": ")") + model + R"(", "shading": ")" +
                                     GetParam() + R"(", "texture": )" + coarseChecker + "}";
        scene::Scene objects = parseWithAssets(R"({
          "camera": {"eye": [0, 0.9, 5], "target": [0, 0.8, 0]},)" +
                                                   lights + R"(
          "objects": [
            {"mesh": "sphere", "material": )" + material +
                                                   R"(,
             "transform": [{"translate": [-1.1, 0.9, 0]}, {"rotate": {"axis": [0, 1, 0], "degrees": 30}}]},
            {"mesh": "cube", "material": )" + material +
                                                   R"(,
             "transform": [{"translate": [1.2, 0.7, 0]}, {"rotate": {"axis": [0, 1, 0], "degrees": 35}},
                           {"scale": 0.8}]}]
        })",
                                               "textured");
        // Larger than the other tests' pictures, so the cube's side face keeps its texels at
        // a pixel or more.
        expectMatchesReference(objects, {192, 144},
                               std::string("textured ") + model + "/" + GetParam());
        scene::Scene floor =
            parseWithAssets(R"({
          "camera": {"eye": [0, 6, 2], "target": [0, 0, 0]},)" +
                                lights + R"(
          "objects": [
            {"mesh": "plane", "material": )" +
                                material.substr(0, material.size() - 1) +
                                R"(, "uvScale": [2, 2]}, "transform": [{"scale": 2.5}]}]
        })",
                            "textured-floor");
        expectMatchesReference(floor, referenceTestSize,
                               std::string("textured floor ") + model + "/" + GetParam());
    }
}

INSTANTIATE_TEST_SUITE_P(Modes, TexturedEveryShading,
                         ::testing::Values("phong", "gouraud", "flat"));

// An OBJ's own vt, as written: a quad whose uvs cover the image twice, mirrored in u.
TEST(TextureMatch, ObjUvsAsWritten) {
    const std::filesystem::path obj = testing::assetDirectory() / "quad.obj";
    {
        std::ofstream out(obj);
        out << "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\n"
               "vt 2 0\nvt 0 0\nvt 0 2\nvt 2 2\n"
               "vn 0 0 1\nf 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\n";
    }
    testing::writeAsset("quadrants.png", testing::quadrants(16));
    scene::Scene scene = parseWithAssets(R"({
      "camera": {"eye": [0, 0, 3], "target": [0, 0, 0]},
      "lights": [{"type": "directional", "direction": [0, 0, -1]}],
      "objects": [{"mesh": {"file": "quad.obj"},
                   "material": {"model": "lambert", "ra": 0, "texture": {"file": "quadrants.png"}}}]
    })",
                                         "obj-uvs");
    expectMatchesReference(scene, referenceTestSize, "textured obj");
    // u runs from 2 at the left to 0 at the right: the leftmost quarter of the quad shows the
    // image's right half (green above, white below).
    const io::Image gpu =
        render::renderOffscreen(testing::sharedRenderer(), scene, referenceTestSize);
    // The quad spans x = 36 to 92 and y = 20 to 76; (42, 26) lies in its top-left eighth.
    const io::Rgba topLeft = gpu.at(42, 26), bottomLeft = gpu.at(42, 70);
    EXPECT_GT(topLeft.g, 200);
    EXPECT_LT(topLeft.r, 50);
    EXPECT_GT(bottomLeft.r, 200);
    EXPECT_GT(bottomLeft.b, 200);
}

// A PNG file of the checker and the procedural checker give the same picture.
TEST(TextureMatch, PngFileEqualsProceduralChecker) {
    testing::writeAsset("checker.png", scene::makeChecker(coarseCheckerDesc(8))->image);
    const auto sceneWith = [](const std::string& texture) {
        return parseWithAssets(R"({
          "camera": {"eye": [0, 2, 4], "target": [0, 0, 0]},
          "lights": [{"type": "point", "position": [2, 3, 3]}],
          "objects": [{"mesh": "sphere", "material": {"texture": )" +
                                   texture + R"(}}]
        })",
                               "png-vs-checker");
    };
    scene::Scene fromFile = sceneWith(R"({"file": "checker.png"})");
    scene::Scene procedural =
        sceneWith(R"({"checker": {"squares": [6, 3], "colors": [[1, 0.9, 0.2], [0.2, 0.3, 1]]}})");
    const io::Image a =
        render::renderOffscreen(testing::sharedRenderer(), fromFile, referenceTestSize);
    const io::Image b =
        render::renderOffscreen(testing::sharedRenderer(), procedural, referenceTestSize);
    EXPECT_EQ(a.bytes(), b.bytes());
}

// Seen from above with -z up on the screen, the plane shows the image upright: red at the
// top left, green top right, blue bottom left, white bottom right.
TEST(TextureOrientation, PlaneIsUprightFromAbove) {
    testing::writeAsset("quadrants.png", testing::quadrants(16));
    scene::Scene scene = parseWithAssets(R"({
      "camera": {"eye": [0, 3, 0], "target": [0, 0, 0], "up": [0, 0, -1]},
      "objects": [{"mesh": "plane", "material": {"model": "constant", "texture": {"file": "quadrants.png"}}}]
    })",
                                         "plane-orientation");
    for (const io::Image& image :
         {render::renderOffscreen(testing::sharedRenderer(), scene, {64, 64}),
          reference::renderReference(scene, {64, 64}).image}) {
        EXPECT_EQ(image.at(24, 24), (io::Rgba{255, 0, 0, 255}));
        EXPECT_EQ(image.at(40, 24), (io::Rgba{0, 255, 0, 255}));
        EXPECT_EQ(image.at(24, 40), (io::Rgba{0, 0, 255, 255}));
        EXPECT_EQ(image.at(40, 40), (io::Rgba{255, 255, 255, 255}));
    }
}

// The sphere's u = 0 is the +z meridian and grows towards +x; its north pole is the top row.
// Seen from +x, the middle of the picture is u = 0.25, in the image's left half: red above
// the equator, blue below. Seen from -x (u = 0.75): green above, white below.
TEST(TextureOrientation, SphereIsUprightAndNotMirrored) {
    testing::writeAsset("quadrants.png", testing::quadrants(16));
    const auto seenFrom = [](const char* eye) {
        return parseWithAssets(std::string(R"({"camera": {"eye": )") + eye +
                                   R"(, "target": [0, 0, 0]},
          "objects": [{"mesh": "sphere", "material": {"model": "constant", "texture": {"file": "quadrants.png"}}}]
        })",
                               "sphere-orientation");
    };
    scene::Scene east = seenFrom("[4, 0, 0]");
    scene::Scene west = seenFrom("[-4, 0, 0]");
    for (const io::Image& image :
         {render::renderOffscreen(testing::sharedRenderer(), east, {64, 64}),
          reference::renderReference(east, {64, 64}).image}) {
        EXPECT_EQ(image.at(32, 24), (io::Rgba{255, 0, 0, 255}));
        EXPECT_EQ(image.at(32, 40), (io::Rgba{0, 0, 255, 255}));
    }
    for (const io::Image& image :
         {render::renderOffscreen(testing::sharedRenderer(), west, {64, 64}),
          reference::renderReference(west, {64, 64}).image}) {
        EXPECT_EQ(image.at(32, 24), (io::Rgba{0, 255, 0, 255}));
        EXPECT_EQ(image.at(32, 40), (io::Rgba{255, 255, 255, 255}));
    }
}

// Two materials naming one file share one texture object.
TEST(TextureSharing, OneGlTexturePerFile) {
    testing::writeAsset("quadrants.png", testing::quadrants(16));
    scene::Scene scene = parseWithAssets(R"({
      "camera": {"eye": [0, 0, 6], "target": [0, 0, 0]},
      "materials": {"a": {"model": "lambert", "texture": {"file": "quadrants.png"}},
                    "b": {"model": "phong", "texture": {"file": "./quadrants.png"}}},
      "objects": [{"mesh": "sphere", "material": "a", "transform": [{"translate": [-1.5, 0, 0]}]},
                  {"mesh": "cube", "material": "b", "transform": [{"translate": [1.5, 0, 0]}]},
                  {"mesh": "plane", "material": {"texture": {"file": "quadrants.png"}}}]
    })",
                                         "sharing");
    EXPECT_EQ(scene.surfaceOf(0).texture.texture, scene.surfaceOf(1).texture.texture);
    EXPECT_EQ(scene.surfaceOf(0).texture.texture, scene.surfaceOf(2).texture.texture);
    testing::glContext(); // a fresh renderer, so its cache holds only this scene's textures
    render::Renderer renderer;
    render::renderOffscreen(renderer, scene, {64, 64});
    EXPECT_EQ(renderer.textures().size(), 1u);
}

} // namespace
} // namespace shadelab
