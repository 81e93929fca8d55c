// SPDX-License-Identifier: MIT
// The committed images of the built-in scenes are exactly what the generator makes, so
// `make textures` is the whole story of where they come from.

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include <gtest/gtest.h>

#include "TextureGenerator.h"
#include "io/ImageDecode.h"

namespace shadelab::tools {
namespace {

TEST(GeneratedTextures, CommittedFilesMatchTheGenerator) {
    ASSERT_GE(generatedTextures().size(), 10u);
    for (const GeneratedTexture& texture : generatedTextures()) {
        const std::filesystem::path file =
            std::filesystem::path(SHADELAB_SCENES_DIR) / texture.fileName;
        std::ifstream in(file, std::ios::binary);
        ASSERT_TRUE(in) << file << " is missing; run `make textures`";
        const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                              std::istreambuf_iterator<char>());
        const io::Image committed = io::decodeImage(bytes);
        const io::Image generated = texture.make();
        EXPECT_EQ(committed.width(), generated.width()) << texture.fileName;
        EXPECT_EQ(committed.height(), generated.height()) << texture.fileName;
        EXPECT_TRUE(committed.bytes() == generated.bytes())
            << texture.fileName << " differs from the generator; run `make textures`";
    }
}

// Cube-map faces meet without a seam: the edge texels of two neighbouring faces sample
// directions a texel apart, so their colours differ little.
TEST(GeneratedTextures, SkyCubeFacesMeetWithoutASeam) {
    io::Image px, pz;
    for (const GeneratedTexture& texture : generatedTextures()) {
        if (texture.fileName == "textures/sky-px.png") {
            px = texture.make();
        } else if (texture.fileName == "textures/sky-pz.png") {
            pz = texture.make();
        }
    }
    ASSERT_GT(px.width(), 0);
    // +z's right edge (s = 1, x = +1) meets +x's left edge (s = 0, z = +1).
    int worst = 0;
    for (int row = 0; row < px.height(); ++row) {
        const io::Rgba a = pz.at(pz.width() - 1, row), b = px.at(0, row);
        worst = std::max({worst, std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
    }
    EXPECT_LE(worst, 12);
}

} // namespace
} // namespace shadelab::tools
