// SPDX-License-Identifier: MIT
// Work in proportion to the input: an image whose header claims far more pixels than its bytes
// can hold is refused as truncated before its pixels are allocated (io/PngDecode.cpp: deflate
// expands a byte to at most 1032; io/JpegDecode.cpp: a Huffman-coded block costs a bit or two).

#include <zlib.h>

#include <chrono>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "TestImages.h"
#include "io/ImageDecode.h"
#include "io/PngFile.h"

namespace shadelab::io {
namespace {

void put32(std::vector<std::uint8_t>& out, std::uint32_t v) {
    for (int shift = 24; shift >= 0; shift -= 8) {
        out.push_back(static_cast<std::uint8_t>(v >> shift));
    }
}

void chunk(std::vector<std::uint8_t>& png, const char* type,
           const std::vector<std::uint8_t>& data) {
    put32(png, static_cast<std::uint32_t>(data.size()));
    std::vector<std::uint8_t> typed(type, type + 4);
    typed.insert(typed.end(), data.begin(), data.end());
    png.insert(png.end(), typed.begin(), typed.end());
    put32(png, static_cast<std::uint32_t>(crc32(0, typed.data(), static_cast<uInt>(typed.size()))));
}

// The file: a header of 8000 x 8000 16-bit RGBA, then `rows` rows of data (all zero,
// so deflate packs them as tightly as it can), then the end.
std::vector<std::uint8_t> claimingPng(int rows) {
    std::vector<std::uint8_t> png{0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    std::vector<std::uint8_t> header;
    put32(header, 8000);
    put32(header, 8000);
    header.insert(header.end(), {16, 6, 0, 0, 0}); // 16 bits, RGBA, deflate, filter 0, no Adam7
    chunk(png, "IHDR", header);
    const std::vector<std::uint8_t> raw(static_cast<std::size_t>(rows) * (1 + 8000 * 8), 0);
    uLongf size = compressBound(static_cast<uLong>(raw.size()));
    std::vector<std::uint8_t> packed(size);
    EXPECT_EQ(compress2(packed.data(), &size, raw.data(), static_cast<uLong>(raw.size()), 9), Z_OK);
    packed.resize(size);
    chunk(png, "IDAT", packed);
    chunk(png, "IEND", {});
    return png;
}

std::string refusal(const std::vector<std::uint8_t>& bytes, double& seconds) {
    const auto start = std::chrono::steady_clock::now();
    std::string message;
    try {
        decodeImage(bytes);
    } catch (const IoError& e) {
        message = e.what();
    }
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return message;
}

TEST(ProportionalDecode, APngClaimingFarMoreThanItsBytesIsRefusedAtOnce) {
    const std::vector<std::uint8_t> png = claimingPng(4);
    std::printf("[ measured ] the claiming PNG is %zu bytes\n", png.size());
    EXPECT_LE(png.size(), 400u);
    double seconds = 0.0;
    const std::string message = refusal(png, seconds);
    std::printf("[ measured ] refused in %.4f s: %s\n", seconds, message.c_str());
    EXPECT_NE(message.find("8000x8000"), std::string::npos) << message;
    EXPECT_NE(message.find("truncated"), std::string::npos) << message;
    // The 512 MB of rows were never allocated nor decoded: before, this took 1.2 s.
    EXPECT_LT(seconds, 0.1);
}

TEST(ProportionalDecode, AJpegClaimingFarMoreBlocksThanItsBytesIsRefused) {
    for (const auto kind : {testing::JpegKind::Baseline, testing::JpegKind::Progressive}) {
        std::vector<std::uint8_t> jpeg = testing::writeJpeg(kind);
        // The frame header (SOF0 or SOF2): length, precision, then height and width.
        bool patched = false;
        for (std::size_t i = 0; i + 8 < jpeg.size() && !patched; ++i) {
            if (jpeg[i] == 0xFF && (jpeg[i + 1] == 0xC0 || jpeg[i + 1] == 0xC2)) {
                jpeg[i + 5] = 8000 >> 8;
                jpeg[i + 6] = 8000 & 255;
                jpeg[i + 7] = 8000 >> 8;
                jpeg[i + 8] = 8000 & 255;
                patched = true;
            }
        }
        ASSERT_TRUE(patched);
        double seconds = 0.0;
        const std::string message = refusal(jpeg, seconds);
        EXPECT_NE(message.find("8000x8000"), std::string::npos) << message;
        EXPECT_NE(message.find("truncated"), std::string::npos) << message;
        EXPECT_LT(seconds, 0.1);
    }
}

TEST(ProportionalDecode, ImagesThatHoldTheirPixelsStillDecode) {
    // The bound only refuses what cannot be: every variant of the decoders' own tests passes.
    for (const auto kind : {testing::JpegKind::Baseline, testing::JpegKind::Progressive,
                            testing::JpegKind::Grey, testing::JpegKind::Cmyk}) {
        EXPECT_EQ(decodeImage(testing::writeJpeg(kind)).width(), testing::patternWidth);
    }
    EXPECT_EQ(decodeImage(testing::writePng(6, 16, false)).width(), testing::patternWidth);
    EXPECT_EQ(decodeImage(testing::writePng(2, 8, true)).width(), testing::patternWidth);
}

} // namespace
} // namespace shadelab::io
