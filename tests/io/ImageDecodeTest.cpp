// SPDX-License-Identifier: MIT
// The texture decoders (libpng, libjpeg-turbo) on every variant real files come in, and on
// truncated and corrupt files, which must give one clear IoError line and never a picture.

#include <png.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "TestImages.h"
#include "io/ImageDecode.h"
#include "io/PngFile.h"

namespace shadelab::io {
namespace {

using namespace testing;

std::string errorOf(const std::vector<std::uint8_t>& bytes) {
    try {
        decodeImage(bytes);
    } catch (const IoError& e) {
        return e.what();
    }
    return "decoded";
}

struct PngVariant {
    const char* name;
    int colorType;
    int bitDepth;
};

TEST(ImageDecode, EveryPngVariantDecodesToItsStoredValues) {
    const PngVariant variants[] = {
        {"grey 1-bit", PNG_COLOR_TYPE_GRAY, 1},
        {"grey 4-bit", PNG_COLOR_TYPE_GRAY, 4},
        {"grey 8-bit", PNG_COLOR_TYPE_GRAY, 8},
        {"grey 16-bit", PNG_COLOR_TYPE_GRAY, 16},
        {"grey+alpha 8", PNG_COLOR_TYPE_GRAY_ALPHA, 8},
        {"grey+alpha 16", PNG_COLOR_TYPE_GRAY_ALPHA, 16},
        {"palette 4-bit", PNG_COLOR_TYPE_PALETTE, 4},
        {"palette 8-bit", PNG_COLOR_TYPE_PALETTE, 8},
        {"rgb 8", PNG_COLOR_TYPE_RGB, 8},
        {"rgb 16", PNG_COLOR_TYPE_RGB, 16},
        {"rgba 8", PNG_COLOR_TYPE_RGBA, 8},
        {"rgba 16", PNG_COLOR_TYPE_RGBA, 16},
    };
    for (const PngVariant& v : variants) {
        for (const bool interlaced : {false, true}) {
            const std::string label = std::string(v.name) + (interlaced ? " interlaced" : "");
            const std::vector<std::uint8_t> file = writePng(v.colorType, v.bitDepth, interlaced);
            const ImageInfo info = imageInfo(file);
            EXPECT_EQ(info.width, patternWidth) << label;
            EXPECT_EQ(info.height, patternHeight) << label;
            const Image image = decodeImage(file);
            ASSERT_EQ(image.width(), patternWidth) << label;
            ASSERT_EQ(image.height(), patternHeight) << label;
            int wrong = 0;
            for (int y = 0; y < patternHeight; ++y) {
                for (int x = 0; x < patternWidth; ++x) {
                    const Rgba p = image.at(x, y);
                    const std::uint8_t got[4] = {p.r, p.g, p.b, p.a};
                    for (int c = 0; c < 4; ++c) {
                        wrong += got[c] != expectedPng(v.colorType, v.bitDepth, x, y, c);
                    }
                }
            }
            EXPECT_EQ(wrong, 0) << label << ": samples other than stored";
        }
    }
}

TEST(ImageDecode, EveryJpegVariantDecodesWithinQuality100sError) {
    for (const JpegKind kind :
         {JpegKind::Baseline, JpegKind::Progressive, JpegKind::Grey, JpegKind::Cmyk}) {
        const std::vector<std::uint8_t> file = writeJpeg(kind);
        const Image image = decodeImage(file);
        ASSERT_EQ(image.width(), patternWidth);
        ASSERT_EQ(image.height(), patternHeight);
        int worst = 0;
        for (int y = 0; y < patternHeight; ++y) {
            for (int x = 0; x < patternWidth; ++x) {
                const Rgba p = image.at(x, y);
                const std::uint8_t got[4] = {p.r, p.g, p.b, p.a};
                for (int c = 0; c < 4; ++c) {
                    worst = std::max(worst, std::abs(got[c] - expectedJpeg(kind, x, y, c)));
                }
            }
        }
        // Quality 100, 4:4:4: the DCT's rounding alone.
        EXPECT_LE(worst, 4) << "kind " << static_cast<int>(kind);
    }
    // Progressive and baseline are the same picture.
    const Image baseline = decodeImage(writeJpeg(JpegKind::Baseline));
    const Image progressive = decodeImage(writeJpeg(JpegKind::Progressive));
    int differ = 0;
    for (std::size_t i = 0; i < baseline.bytes().size(); ++i) {
        differ += std::abs(baseline.bytes()[i] - progressive.bytes()[i]) > 2;
    }
    EXPECT_EQ(differ, 0);
}

TEST(ImageDecode, TruncatedAndCorruptFilesGiveOneClearLine) {
    const std::vector<std::uint8_t> png = writePng(PNG_COLOR_TYPE_RGB, 8, false);
    const std::vector<std::uint8_t> jpeg = writeJpeg(JpegKind::Baseline);
    const auto cut = [](std::vector<std::uint8_t> bytes, std::size_t keep) {
        bytes.resize(keep);
        return bytes;
    };
    EXPECT_EQ(errorOf(cut(png, png.size() / 2)),
              "corrupt PNG data (the file ends early (truncated))");
    // Cut in its entropy data, libjpeg would draw the rest grey; cut in its tables, it stops.
    EXPECT_EQ(errorOf(cut(jpeg, jpeg.size() * 9 / 10)),
              "corrupt JPEG data (Premature end of JPEG file)");
    EXPECT_EQ(errorOf(cut(jpeg, 300)),
              "corrupt JPEG data (Invalid JPEG file structure: missing SOS marker)");
    std::vector<std::uint8_t> badCrc = png;
    badCrc[29] ^= 0xFF; // inside IHDR: its CRC no longer matches
    EXPECT_EQ(errorOf(badCrc), "corrupt PNG data (IHDR: CRC error)");
    std::vector<std::uint8_t> badJpeg = jpeg;
    for (std::size_t i = jpeg.size() / 2; i < jpeg.size() / 2 + 40; ++i) {
        badJpeg[i] = 0xFF; // markers where entropy data should be
    }
    const std::string message = errorOf(badJpeg);
    EXPECT_EQ(message.rfind("corrupt JPEG data (", 0), 0u) << message;
    EXPECT_EQ(errorOf({0x47, 0x49, 0x46, 0x38}), "not a PNG or JPEG file");
    for (const std::string& m : {errorOf(cut(png, 20)), message}) {
        EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    }
}

// The stb_image reproducer of issue 21 (a Huffman table the file never defines): refused.
TEST(ImageDecode, TheStbHuffmanReproducerIsRefused) {
    std::ifstream in(SHADELAB_IMAGE_REGRESSIONS "/stb-jpeg-huffman-oob.jpg", std::ios::binary);
    const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                          std::istreambuf_iterator<char>());
    ASSERT_EQ(bytes.size(), 260u);
    const std::string message = errorOf(bytes);
    EXPECT_EQ(message.rfind("corrupt JPEG data (", 0), 0u) << message;
}

} // namespace
} // namespace shadelab::io
