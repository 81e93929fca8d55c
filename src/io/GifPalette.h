// SPDX-License-Identifier: MIT
#pragma once
// The palette of an animated GIF, chosen by code of our own (docs/animate.md, "The GIF"):
//
// - PaletteHistogram counts the colours of every frame, so one palette serves the whole
//   animation and a colour does not flicker from frame to frame.
// - choosePalette() keeps the colours exactly when there are at most `maxColors` of them;
//   otherwise it cuts the colour cube into boxes (each time the box whose colours are spread
//   the most, at the plane that leaves the least squared error on both sides) and refines the
//   boxes' means with a few rounds of k-means.
// - PaletteMapper gives each pixel its nearest entry and passes the rounding error on to the
//   pixels not yet mapped (Floyd-Steinberg, serpentine), so a smooth sky becomes a fine
//   pattern of two neighbouring entries instead of bands.

#include <array>
#include <cstdint>
#include <vector>

#include "io/Image.h"

namespace shadelab::io {

using PaletteColor = std::array<std::uint8_t, 3>;

class PaletteHistogram {
public:
    PaletteHistogram();
    // Counts the RGB of every pixel (alpha is ignored: a GIF frame here is opaque).
    void add(const Image& frame);

    // A bin holds the colours that share their top `binBits` bits a channel; it keeps their
    // count and sums, so its mean is exact.
    static constexpr int binBits = 6;
    struct Bin {
        std::uint64_t count = 0;
        std::array<std::uint64_t, 3> sum{};
    };
    const std::vector<Bin>& bins() const { return bins_; }
    // The distinct colours seen, while there are at most `exactLimit` of them; empty after.
    const std::vector<PaletteColor>& exactColors() const { return exact_; }
    bool overflowed() const { return overflowed_; }
    static constexpr std::size_t exactLimit = 256;

private:
    std::vector<Bin> bins_;
    std::vector<PaletteColor> exact_;
    std::vector<std::uint32_t> exactKeys_; // sorted, for the look-up
    bool overflowed_ = false;
};

// At most `maxColors` (2 to 256) entries; at least one.
std::vector<PaletteColor> choosePalette(const PaletteHistogram& histogram, int maxColors = 256);

// Maps frames onto one palette: one palette index a pixel, row by row. The nearest entry of
// each colour met is remembered, for every frame of the animation.
class PaletteMapper {
public:
    explicit PaletteMapper(std::vector<PaletteColor> palette);
    const std::vector<PaletteColor>& palette() const { return palette_; }

    // `dithering` scales the error passed on: 0 maps each pixel to its nearest entry alone,
    // 1 is full Floyd-Steinberg.
    std::vector<std::uint8_t> map(const Image& frame, float dithering);

private:
    std::uint8_t nearest(std::uint32_t rgb);
    std::vector<PaletteColor> palette_;
    std::vector<std::uint16_t> known_; // 0: not yet looked up; else the nearest index + 1
};

} // namespace shadelab::io
