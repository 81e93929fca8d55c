// SPDX-License-Identifier: MIT
// An OBJ model's MTL maps in the scene loader (issue 29, point 8; docs/scene-format.md, "OBJ
// maps"): map_Bump / bump / norm become the normal map (a grey one made into normals, -bm its
// normalStrength), map_Ks the specular map, map_Ns the roughness map (its scalar channel), and
// map_d the colour texture's alpha; options that are not drawn, a missing image and replaced
// maps are one warning line each, and bad options or values one located error. The files are
// scripts/make-obj-models.py's (tests/data/obj-models/maps.*): a strip of quads, one material
// each, so part K + 1 has the K-th material of maps.mtl.

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "io/PngFile.h"
#include "scene/SceneLoader.h"
#include "scene/loader/MtlImages.h"

namespace shadelab::scene {
namespace {

const std::filesystem::path models = SHADELAB_OBJ_MODELS_DIR;

Scene load(const std::filesystem::path& folder, const std::string& file,
           const std::string& material = "") {
    return parseScene(R"({"camera": {"eye": [0, 0, 3], "target": [0, 0, 0]},
                          "objects": [{"name": "strip", "mesh": {"file": ")" +
                          file + "\"}" + material + "}]}",
                      "m.json", folder);
}

// The part of maps.obj with this material (the strip's parts are in maps.mtl's order).
const SurfaceMaterial& part(const Scene& scene, const std::string& material) {
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        if (scene.objects[i].name == "strip/" + material) {
            return scene.surfaceOf(static_cast<int>(i));
        }
    }
    throw std::runtime_error("no part " + material);
}

std::string warningWith(const Scene& scene, const std::string& text) {
    for (const std::string& line : scene.meshWarnings) {
        if (line.find(text) != std::string::npos) {
            return line;
        }
    }
    return "no warning has: " + text;
}

io::Image image(const char* name) {
    return io::readPng(models / name);
}

// Whether `t` is the image file `name` as it is.
bool holds(const SurfaceTexture& t, const char* name) {
    return t && t.texture->image.bytes() == image(name).bytes();
}

TEST(ObjMaps, NormAndAColourMapBumpAreTheNormalMapAndBmItsStrength) {
    const Scene scene = load(models, "maps.obj");
    const SurfaceMaterial& m = part(scene, "normals");
    EXPECT_TRUE(holds(m.maps.normal, "tilt.png"));
    EXPECT_EQ(m.params.normalStrength, 0.5f);
    EXPECT_TRUE(holds(m.texture, "checker.png"));
    EXPECT_EQ(m.params.rd, glm::vec3(0.8f)) << "Kd multiplies map_Kd";
    EXPECT_EQ(m.params.alphaMode, lighting::AlphaMode::Opaque);
    // norm wins over the map_Bump before it, which is said not to be drawn.
    const SurfaceMaterial& r = part(scene, "replaced");
    EXPECT_TRUE(holds(r.maps.normal, "tilt.png"));
    EXPECT_EQ(r.params.normalStrength, 1.0f) << "no -bm: the map's own tilt";
    EXPECT_NE(warningWith(scene, "map_Bump 'heights.png' is not drawn").find("line 36"),
              std::string::npos)
        << warningWith(scene, "heights.png");
}

// A grey map_Bump is a height map h: n = normalize(-dh/du, -dh/dv, 1) with central
// differences in texel units, v up the image; -clamp on stretches the edge texels.
TEST(ObjMaps, AGreyBumpMapIsMadeIntoNormals) {
    const Scene scene = load(models, "maps.obj");
    const SurfaceMaterial& m = part(scene, "heights");
    ASSERT_TRUE(m.maps.normal);
    EXPECT_EQ(m.maps.normal.sampling.wrap, TextureWrap::Clamp);
    const io::Image h = image("heights.png");
    const io::Image& n = m.maps.normal.texture->image;
    ASSERT_EQ(n.width(), 16);
    const auto at = [&](int x, int y) {
        return h.at(std::clamp(x, 0, 15), std::clamp(y, 0, 15)).r / 255.0;
    };
    for (const auto& [x, y] : {std::pair{0, 0}, {3, 5}, {8, 8}, {15, 12}}) {
        const double du = (at(x + 1, y) - at(x - 1, y)) / 2.0;
        const double dv = (at(x, y - 1) - at(x, y + 1)) / 2.0;
        const double length = std::sqrt(du * du + dv * dv + 1.0);
        const io::Rgba texel = n.at(x, y);
        EXPECT_NEAR(texel.r, 255.0 * (0.5 - 0.5 * du / length), 0.5) << x << ", " << y;
        EXPECT_NEAR(texel.g, 255.0 * (0.5 - 0.5 * dv / length), 0.5) << x << ", " << y;
        EXPECT_NEAR(texel.b, 255.0 * (0.5 + 0.5 / length), 0.5) << x << ", " << y;
    }
    // Where the bumps rise to the right, the normal leans left (red below 128).
    EXPECT_LT(n.at(2, 0).r, 124);
    EXPECT_GT(n.at(10, 0).r, 132);
}

TEST(ObjMaps, MapKsIsTheSpecularMapAndMapNsTheRoughnessMap) {
    const Scene scene = load(models, "maps.obj");
    const SurfaceMaterial& shiny = part(scene, "shiny");
    EXPECT_TRUE(holds(shiny.maps.specular, "spec.png"));
    EXPECT_EQ(shiny.params.h, 40.0f);
    // -imfchan g: the roughness map's red is spec.png's green, which multiplies h.
    ASSERT_TRUE(shiny.maps.roughness);
    const io::Image spec = image("spec.png");
    for (const auto& [x, y] : {std::pair{0, 0}, {2, 0}, {5, 7}}) {
        EXPECT_EQ(shiny.maps.roughness.texture->image.at(x, y).r, spec.at(x, y).g);
    }
    // A grey map_Ns is the roughness map as it is (the luminance of a grey is the grey).
    const SurfaceMaterial& grey = part(scene, "grey-exponent");
    EXPECT_TRUE(holds(grey.maps.roughness, "ramp.png"));
}

TEST(ObjMaps, MapDIsTheTexturesAlphaAndMakesThePartSeeThrough) {
    const Scene scene = load(models, "maps.obj");
    // An RGB mask: its luminance is the alpha of map_Kd's texels.
    const SurfaceMaterial& cut = part(scene, "cutout");
    ASSERT_TRUE(cut.texture);
    const io::Image checker = image("checker.png"), mask = image("mask.png");
    for (const auto& [x, y] : {std::pair{0, 0}, {8, 8}, {4, 9}, {12, 3}}) {
        const io::Rgba t = cut.texture.texture->image.at(x, y);
        const io::Rgba c = checker.at(x, y);
        EXPECT_EQ((io::Rgba{t.r, t.g, t.b, 255}), c) << x << ", " << y;
        EXPECT_EQ(t.a, mask.at(x, y).r) << x << ", " << y;
    }
    EXPECT_EQ(cut.texture.texture->image.at(0, 0).a, 0);
    EXPECT_EQ(cut.texture.texture->image.at(8, 8).a, 255);
    EXPECT_EQ(cut.params.alphaMode, lighting::AlphaMode::Blend);
    EXPECT_EQ(cut.params.rd, glm::vec3(1.0f)) << "map_Kd without Kd shows as it is";
    // map_d alone, of an image with alpha: a white texture with that alpha; Kd stays rd.
    const SurfaceMaterial& leaf = part(scene, "leaf");
    ASSERT_TRUE(leaf.texture);
    EXPECT_EQ(leaf.texture.texture->image.at(1, 3), (io::Rgba{255, 255, 255, 255}));
    EXPECT_EQ(leaf.texture.texture->image.at(6, 3), (io::Rgba{255, 255, 255, 0}));
    EXPECT_EQ(leaf.params.rd, glm::vec3(0.5f));
    EXPECT_EQ(leaf.params.alphaMode, lighting::AlphaMode::Blend);
    // The object's material asking for a mask keeps it: a cut-out, not a blend.
    const Scene masked = load(models, "maps.obj", R"(, "material": {"alphaMode": "mask"})");
    EXPECT_EQ(part(masked, "cutout").params.alphaMode, lighting::AlphaMode::Mask);
    EXPECT_EQ(part(masked, "normals").params.alphaMode, lighting::AlphaMode::Mask)
        << "a part without map_d keeps the object's mode";
}

TEST(ObjMaps, OptionsNotDrawnAndAMissingImageAreOneLineEach) {
    const Scene scene = load(models, "maps.obj");
    const std::string kd = warningWith(scene, "map_Kd has");
    EXPECT_NE(kd.find("maps.obj: material library 'maps.mtl', line 29: map_Kd has "
                      "-o 0.5 0 0, -mm 0 0.5, -bm 2 (bump maps only), which shadelab does not "
                      "draw; the map is drawn without them"),
              std::string::npos)
        << kd;
    const std::string ks = warningWith(scene, "map_Ks has");
    EXPECT_NE(ks.find("line 30: map_Ks has -imfchan r (scalar maps only), which shadelab does "
                      "not draw; the map is drawn without it"),
              std::string::npos)
        << ks;
    EXPECT_EQ(ks.find("-s"), std::string::npos) << "-s 1 1 1 changes nothing";
    const std::string missing = warningWith(scene, "nowhere.png");
    EXPECT_NE(missing.find("material library 'maps.mtl', line 33: the image 'nowhere.png' of "
                           "map_Bump is not in the model's folder; the part is drawn without "
                           "its normal map (put the image beside the .mtl, or fix its name "
                           "there)"),
              std::string::npos)
        << missing;
    EXPECT_FALSE(part(scene, "missing").maps.normal);
    for (const std::string& line : scene.meshWarnings) {
        EXPECT_EQ(line.find('\n'), std::string::npos) << line;
    }
}

// The image rules themselves, on images small enough to work out by hand.
TEST(MtlImages, ChannelsHeightsAndAlphaOfAnotherSize) {
    using namespace loader;
    const io::Rgba texel{200, 100, 50, 30};
    EXPECT_EQ(channelOf(texel, 'r'), 200);
    EXPECT_EQ(channelOf(texel, 'g'), 100);
    EXPECT_EQ(channelOf(texel, 'b'), 50);
    EXPECT_EQ(channelOf(texel, 'm'), 30);
    EXPECT_EQ(channelOf(texel, 'l'), 118); // 0.2126 * 200 + 0.7152 * 100 + 0.0722 * 50 = 117.66
    // A ramp 0, 51, 102, 153 (h = 0, 0.2, 0.4, 0.6) repeating: at x = 1, dh/dx = 0.2, so
    // n = (-0.2, 0, 1) / |.|; at x = 0 the repeat makes the left neighbour 0.6: dh/dx = -0.2.
    io::Image ramp(4, 1);
    for (int x = 0; x < 4; ++x) {
        const auto v = static_cast<std::uint8_t>(51 * x);
        ramp.set(x, 0, {v, v, v, 255});
    }
    const double n = 1.0 / std::sqrt(1.04);
    const io::Image normals = normalsFromHeights(ramp, 'l', false);
    EXPECT_EQ(normals.at(1, 0),
              (io::Rgba{static_cast<std::uint8_t>(std::lround(127.5 * (1 - 0.2 * n))), 128,
                        static_cast<std::uint8_t>(std::lround(127.5 * (1 + n))), 255}));
    EXPECT_EQ(normals.at(0, 0).r, std::lround(127.5 * (1 + 0.2 * n)));
    EXPECT_EQ(normalsFromHeights(ramp, 'l', true).at(0, 0).r,
              std::lround(127.5 * (1 - 0.1 * 1 / std::sqrt(1.01))))
        << "clamped: the left neighbour is the edge texel itself";
    // A 2 x 1 alpha (0 and 255) under a 4 x 1 colour: texel centres 0.5 / 4 ... read at
    // x = -0.25, 0.25, 0.75, 1.25 of the alpha's texels, repeating.
    const io::Image colour(4, 1, io::Rgba{10, 20, 30, 255});
    io::Image alpha(2, 1);
    alpha.set(0, 0, {0, 0, 0, 255});
    alpha.set(1, 0, {255, 255, 255, 255});
    const io::Image mixed = withAlpha(colour, alpha, 'l', false);
    EXPECT_EQ(mixed.at(0, 0), (io::Rgba{10, 20, 30, 64})); // 0.75 * 0 + 0.25 * 255, repeated
    EXPECT_EQ(mixed.at(1, 0).a, 64);                       // 0.75 * 0 + 0.25 * 255
    EXPECT_EQ(mixed.at(2, 0).a, 191);
    EXPECT_EQ(withAlpha(colour, alpha, 'l', true).at(0, 0).a, 0) << "clamped at the edge";
    EXPECT_TRUE(isGrey(ramp));
    EXPECT_FALSE(isGrey(colour));
    EXPECT_FALSE(hasAlpha(colour));
    EXPECT_TRUE(hasAlpha(io::Image(1, 1, texel)));
}

class ObjMapErrors : public ::testing::Test {
protected:
    void SetUp() override {
        dir = std::filesystem::temp_directory_path() /
              ("shadelab-objmaps-" + std::to_string(::getpid()));
        std::filesystem::create_directories(dir / "model");
        std::filesystem::copy_file(models / "tilt.png", dir / "model" / "tilt.png",
                                   std::filesystem::copy_options::overwrite_existing);
        std::ofstream(dir / "model" / "m.obj") << "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"
                                                  "vt 0 0\nvt 1 0\nvt 0 1\nusemtl a\n"
                                                  "f 1/1 2/2 3/3\n";
    }
    void TearDown() override { std::filesystem::remove_all(dir); }

    std::string errorOf(const std::string& mtl) {
        std::ofstream(dir / "model" / "m.mtl") << mtl;
        try {
            load(dir, "model/m.obj");
        } catch (const SceneError& error) {
            return error.what();
        }
        return "loaded";
    }
    std::filesystem::path dir;
};

TEST_F(ObjMapErrors, BadOptionsAndRefusedImagesAreOneLocatedError) {
    const std::string big = errorOf("newmtl a\nKd 1\nnorm -bm 9 tilt.png\n");
    EXPECT_EQ(big.rfind("m.json:2:", 0), 0u) << big;
    EXPECT_NE(big.find("material library 'm.mtl', line 3: norm -bm 9 is out of range for "
                       "normalStrength, which must be in [0, 8]; fix the .mtl file"),
              std::string::npos)
        << big;
    const std::string malformed = errorOf("newmtl a\nmap_Ks -clamp maybe tilt.png\n");
    EXPECT_NE(malformed.find("material library 'm.mtl': line 2: option '-clamp' of 'map_Ks' "
                             "is on or off, not 'maybe'"),
              std::string::npos)
        << malformed;
    const std::string unknown = errorOf("newmtl a\nmap_d -zap tilt.png\n");
    EXPECT_NE(unknown.find("line 2: unknown option '-zap' of 'map_d'"), std::string::npos)
        << unknown;
    const std::string escape = errorOf("newmtl a\nmap_Ns ../outside.png\n");
    EXPECT_NE(escape.find("material library 'm.mtl', line 2: the image '../outside.png' of "
                          "map_Ns lies outside the model's folder"),
              std::string::npos)
        << escape;
    for (const std::string& message : {big, malformed, unknown, escape}) {
        EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
    EXPECT_EQ(errorOf("newmtl a\nnorm -bm 8 tilt.png\n"), "loaded");
}

} // namespace
} // namespace shadelab::scene
