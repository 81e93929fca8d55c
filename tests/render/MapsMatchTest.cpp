// SPDX-License-Identifier: MIT
// A material's maps against the CPU reference (ReferenceCheck.h; docs/lighting.md, "Maps"):
// each map in the models it acts on, the normal map's handedness on a mirrored uv, emission
// in every mode, and the rule that Gouraud and flat ignore the lighting maps. Every case
// also checks that the map changes the picture, so a renderer that ignored it would fail.
// The maps are filtered "linear" (the base level only): the reference reads the base level,
// and these small views minify a map at the sphere's rim and on the tilted tile, where
// mipmapping would blend other levels in (TextureSampling.h).

#include <cmath>
#include <fstream>
#include <numbers>

#include <gtest/gtest.h>

#include "GlTestEnvironment.h"
#include "ReferenceCheck.h"
#include "TestAssets.h"
#include "scene/SceneLoader.h"

namespace shadelab {
namespace {

using testing::expectMatchesReference;
using testing::referenceTestSize;

std::uint8_t byte(double unit) {
    return static_cast<std::uint8_t>(std::lround(255.0 * std::clamp(unit, 0.0, 1.0)));
}

// Gentle bumps: the normal tilts by up to about 20 degrees, smoothly, one period across 16
// texels, each magnified on the sphere and the tile (more texels would be minified there, and
// unfiltered minification aliases differently wherever uv differs by a hair). Neighbours
// differ by about 0.1. While data maps were RGBA8, llvmpipe rounded each filtered normal to
// 8 bits, and the sharp lobes below turned that into 3-5/255 on 1.5-2.5 % of the pixels;
// they are 16-bit now (gl/Texture.h, linear2D), and these cases hold to the threshold.
io::Image bumps() {
    const int side = 16;
    io::Image image(side, side);
    for (int row = 0; row < side; ++row) {
        for (int x = 0; x < side; ++x) {
            const double a = 2.0 * std::numbers::pi * (x + 0.5) / side;
            const double b = 2.0 * std::numbers::pi * (row + 0.5) / side;
            const double nx = 0.25 * std::sin(a), ny = 0.25 * std::cos(b);
            const double nz = std::sqrt(1.0 - nx * nx - ny * ny);
            image.set(x, row,
                      {byte(0.5 * nx + 0.5), byte(0.5 * ny + 0.5), byte(0.5 * nz + 0.5), 255});
        }
    }
    return image;
}

// A normal tilted towards +v (the image's top) everywhere.
io::Image tiltedUp() {
    return io::Image(4, 4, io::Rgba{128, byte(0.5 * 0.6 + 0.5), byte(0.5 * 0.8 + 0.5), 255});
}

// A grey ramp from 0.25 at the left to 1 at the right, in 8 texels.
io::Image greyRamp() {
    io::Image image(8, 8);
    for (int row = 0; row < 8; ++row) {
        for (int x = 0; x < 8; ++x) {
            const std::uint8_t g = byte(0.25 + 0.75 * x / 7.0);
            image.set(x, row, {g, g, g, 255});
        }
    }
    return image;
}

class MapAssets : public ::testing::Environment {
public:
    void SetUp() override {
        testing::writeAsset("bumps.png", bumps());
        testing::writeAsset("tilted-up.png", tiltedUp());
        testing::writeAsset("grey-ramp.png", greyRamp());
        testing::writeAsset("map-quadrants.png", testing::quadrants(16));
    }
};
const auto* const mapAssets = ::testing::AddGlobalTestEnvironment(new MapAssets);

// A sphere seen from its side and a floor tile from above, lit from the side and above, with
// `material` (a JSON object's inside, without braces).
scene::Scene sphereAndTile(const std::string& material) {
    return scene::parseScene(R"({
      "camera": {"eye": [0, 2.2, 5], "target": [0, 0.2, 0]},
      "ambient": 0.3,
      "lights": [{"type": "point", "position": [4, 3, 3]},
                 {"type": "directional", "direction": [-0.6, -1, -0.3], "color": 0.5}],
      "objects": [
        {"mesh": "sphere", "material": {)" +
                                 material + R"(},
         "transform": [{"translate": [-1, 0.6, 0]}, {"scale": 0.9}]},
        {"mesh": "plane", "material": {)" +
                                 material + R"(},
         "transform": [{"translate": [1.1, 0, 0.5]}, {"scale": 0.9}]}]
    })",
                             "maps", testing::assetDirectory());
}

io::Image gpuImage(scene::Scene& scene) {
    return render::renderOffscreen(testing::sharedRenderer(), scene, referenceTestSize);
}

// The scene with `maps` matches the reference, and differs from the one without them.
void expectMapMatchesAndShows(const std::string& base, const std::string& maps,
                              const std::string& label) {
    scene::Scene with = sphereAndTile(base + ", " + maps);
    expectMatchesReference(with, referenceTestSize, label);
    scene::Scene without = sphereAndTile(base);
    EXPECT_NE(gpuImage(with).bytes(), gpuImage(without).bytes())
        << label << ": the map shows nothing";
}

const char* allModels[] = {"constant",      "lambert", "phong", "blinn",
                           "cook-torrance", "strauss", "ward",  "ashikhmin-shirley"};

std::string modelIs(const char* model) {
    return std::string(R"("model": ")") + model + "\"";
}

TEST(MapsMatch, NormalMapInTheIsotropicModels) {
    for (const char* model : {"lambert", "phong", "blinn", "cook-torrance", "strauss"}) {
        expectMapMatchesAndShows(modelIs(model),
                                 R"("normalMap": {"file": "bumps.png", "filter": "linear"})",
                                 std::string("normal map ") + model);
    }
    // Strength 0 is the flat surface: the picture without the map, to the reference's tolerance.
    scene::Scene flat = sphereAndTile(
        R"("model": "phong", "normalMap": {"file": "bumps.png", "filter": "linear"}, "normalStrength": 0)");
    expectMatchesReference(flat, referenceTestSize, "normal map strength 0");
}

// One tilt everywhere: the tangent frame alone decides the picture, in the sharp lobes too.
TEST(MapsMatch, NormalMapOfOneTiltInTheSharpLobes) {
    for (const char* model : {"phong", "ward", "ashikhmin-shirley"}) {
        expectMapMatchesAndShows(modelIs(model),
                                 R"("normalMap": {"file": "tilted-up.png", "filter": "linear"})",
                                 std::string("normal map tilt ") + model);
    }
}

// The sharp anisotropic lobes under a varying normal map, and a normal map over a colour
// texture: the cases that failed while a filtered normal was rounded to 8 bits.
TEST(MapsMatch, NormalMapInTheAnisotropicModels) {
    expectMapMatchesAndShows(R"("model": "ward", "alphaX": 0.3, "alphaY": 0.5)",
                             R"("normalMap": {"file": "bumps.png", "filter": "linear"})",
                             "normal map ward");
    expectMapMatchesAndShows(R"("model": "ashikhmin-shirley", "nu": 8, "nv": 24)",
                             R"("normalMap": {"file": "bumps.png", "filter": "linear"})",
                             "normal map ashikhmin-shirley");
}

TEST(MapsMatch, NormalMapWithTheColourTexture) {
    expectMapMatchesAndShows(
        R"("model": "blinn", "texture": {"file": "map-quadrants.png", "filter": "linear"})",
        R"("normalMap": {"file": "bumps.png", "filter": "linear"}, "normalStrength": 1.5)",
        "normal map textured");
}

// A quad whose u runs right to left (a mirrored uv) and one whose u runs left to right, both
// with a map tilting every normal towards +v, lit from above: the handedness turns the
// mirrored quad's bitangent round, so both tilt up and are lit alike.
TEST(MapsMatch, NormalMapHandednessOnAMirroredUv) {
    const std::filesystem::path dir = testing::assetDirectory();
    std::ofstream(dir / "quad-plain.obj") << "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\n"
                                             "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\n"
                                             "f 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\n";
    std::ofstream(dir / "quad-mirrored.obj") << "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\n"
                                                "vt 1 0\nvt 0 0\nvt 0 1\nvt 1 1\nvn 0 0 1\n"
                                                "f 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\n";
    const auto quad = [](const char* file) {
        return scene::parseScene(std::string(R"({
          "camera": {"eye": [0, 0, 3], "target": [0, 0, 0]},
          "ambient": 0,
          "lights": [{"type": "directional", "direction": [0, -1, -0.3]}],
          "objects": [{"mesh": {"file": ")") +
                                     file + R"("},
                       "material": {"model": "lambert", "rd": 0.8, "normalMap": {"file": "tilted-up.png", "filter": "linear"}}}]
        })",
                                 "handedness", testing::assetDirectory());
    };
    scene::Scene plain = quad("quad-plain.obj"), mirrored = quad("quad-mirrored.obj");
    expectMatchesReference(plain, referenceTestSize, "handedness plain");
    expectMatchesReference(mirrored, referenceTestSize, "handedness mirrored");
    const io::Image a = gpuImage(plain), b = gpuImage(mirrored);
    const io::Rgba centreA = a.at(64, 48), centreB = b.at(64, 48);
    EXPECT_NEAR(centreA.r, centreB.r, 2);
    // Tilted towards the light the quad is brighter than an untilted one would be:
    // 0.8 * (N'.L) with N' = (0, 0.6, 0.8), L = normalize(0, 1, 0.3).
    const double lit = 0.8 * (0.6 + 0.8 * 0.3) / std::sqrt(1.09);
    EXPECT_NEAR(centreA.r, 255.0 * lit, 3.0);
}

TEST(MapsMatch, SpecularMapMultipliesRsOrF0) {
    for (const char* model : {"phong", "blinn", "cook-torrance", "ward", "ashikhmin-shirley"}) {
        expectMapMatchesAndShows(
            modelIs(model) + R"(, "rs": 1, "f0": 0.9, "h": 16)",
            R"("specularMap": {"file": "map-quadrants.png", "filter": "linear"})",
            std::string("specular map ") + model);
    }
}

TEST(MapsMatch, RoughnessMapScalesTheModelsOwnParameter) {
    for (const char* model :
         {"phong", "blinn", "cook-torrance", "strauss", "ward", "ashikhmin-shirley"}) {
        expectMapMatchesAndShows(modelIs(model) + R"(, "smoothness": 0.8)",
                                 R"("roughnessMap": {"file": "grey-ramp.png", "filter": "linear"})",
                                 std::string("roughness map ") + model);
    }
}

TEST(MapsMatch, OcclusionMapDarkensTheAmbientTerm) {
    for (const char* model : {"lambert", "phong", "cook-torrance", "strauss"}) {
        expectMapMatchesAndShows(modelIs(model) + R"(, "ra": 1)",
                                 R"("occlusionMap": {"file": "grey-ramp.png", "filter": "linear"})",
                                 std::string("occlusion map ") + model);
    }
}

TEST(MapsMatch, EmissionInEveryModeAndModel) {
    for (const char* shading : {"phong", "gouraud", "flat"}) {
        for (const char* model : allModels) {
            const std::string base = modelIs(model) + R"(, "shading": ")" + shading + "\"";
            expectMapMatchesAndShows(base, R"("emissive": [0.3, 0.15, 0])",
                                     std::string("emissive ") + model + "/" + shading);
        }
        expectMapMatchesAndShows(
            std::string(R"("model": "lambert", "shading": ")") + shading + "\"",
            R"("emissiveMap": {"file": "map-quadrants.png", "filter": "linear"}, "emissive": 0.5)",
            std::string("emissive map ") + shading);
    }
}

// Gouraud and flat light with the geometric normal and the material's own parameters: the
// lighting maps change nothing there, on the GPU and in the reference alike.
TEST(MapsMatch, GouraudAndFlatIgnoreTheLightingMaps) {
    const std::string maps =
        R"("normalMap": {"file": "bumps.png", "filter": "linear"}, "specularMap": {"file": "map-quadrants.png", "filter": "linear"},
           "roughnessMap": {"file": "grey-ramp.png", "filter": "linear"}, "occlusionMap": {"file": "grey-ramp.png", "filter": "linear"})";
    for (const char* shading : {"gouraud", "flat"}) {
        for (const char* model : {"phong", "cook-torrance", "strauss"}) {
            const std::string base = modelIs(model) + R"(, "shading": ")" + shading + "\"";
            scene::Scene with = sphereAndTile(base + ", " + maps);
            scene::Scene without = sphereAndTile(base);
            EXPECT_EQ(gpuImage(with).bytes(), gpuImage(without).bytes()) << model << "/" << shading;
            EXPECT_EQ(reference::renderReference(with, referenceTestSize).image.bytes(),
                      reference::renderReference(without, referenceTestSize).image.bytes())
                << model << "/" << shading;
        }
    }
}

// With the renderer's maps off (the viewer's N, the page's checkbox) a material draws as if
// it had no maps: byte for byte the picture without them. Its emissive colour, a material
// value and no map, still glows.
TEST(MapsMatch, MapsSwitchedOffDrawTheSurfaceWithoutThem) {
    render::Renderer& renderer = testing::sharedRenderer();
    const render::RendererOptions before = renderer.options();
    scene::Scene mapped = sphereAndTile(
        R"("model": "phong", "emissive": [0.2, 0.1, 0], "normalMap": {"file": "bumps.png"},
           "roughnessMap": {"file": "grey-ramp.png"}, "emissiveMap": {"file": "map-quadrants.png"})");
    scene::Scene plain = sphereAndTile(R"("model": "phong", "emissive": [0.2, 0.1, 0])");
    const io::Image withMaps = gpuImage(mapped);
    render::RendererOptions off = before;
    off.surfaceMaps = false;
    renderer.setOptions(off);
    const io::Image switchedOff = gpuImage(mapped);
    renderer.setOptions(before);
    EXPECT_TRUE(switchedOff.bytes() == gpuImage(plain).bytes());
    EXPECT_NE(switchedOff.bytes(), withMaps.bytes()) << "the maps showed before";
}

} // namespace
} // namespace shadelab
