// SPDX-License-Identifier: MIT
#pragma once
// Test images written with libpng and libjpeg-turbo's encoders, in the variants the decoders
// must read: every PNG colour type and bit depth, interlaced or not, and baseline,
// progressive, greyscale and CMYK JPEG. The pixels are a known pattern, so a decode can be
// checked exactly (PNG) or within a stated tolerance (JPEG, lossy).

#include <cstdint>
#include <vector>

namespace shadelab::io::testing {

inline constexpr int patternWidth = 37; // odd sizes: no variant lines up with 8 x 8 by luck
inline constexpr int patternHeight = 29;

// PNG: colour type (PNG_COLOR_TYPE_*), bit depth 1..16, Adam7 or not, optional tRNS for a
// palette. Sample (x, y, c) of the pattern is patternSample() scaled to the depth.
std::vector<std::uint8_t> writePng(int colorType, int bitDepth, bool interlaced);
// The 8-bit value every PNG variant must decode to at (x, y), channel c of RGBA.
std::uint8_t expectedPng(int colorType, int bitDepth, int x, int y, int c);

enum class JpegKind { Baseline, Progressive, Grey, Cmyk };
// Blocks of colour, quality 100, no chroma subsampling.
std::vector<std::uint8_t> writeJpeg(JpegKind kind);
// The RGB the JPEG's pattern holds at (x, y) (CMYK stored inverted, as Photoshop writes it).
std::uint8_t expectedJpeg(JpegKind kind, int x, int y, int c);

} // namespace shadelab::io::testing
