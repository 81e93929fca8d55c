// SPDX-License-Identifier: MIT
// Frames onto a GIF's palette with Floyd-Steinberg error diffusion (see GifPalette.h).

#include <algorithm>
#include <cmath>

#include "io/GifPalette.h"

namespace shadelab::io {

PaletteMapper::PaletteMapper(std::vector<PaletteColor> palette)
    : palette_(std::move(palette)), known_(std::size_t{1} << 24, 0) {}

std::uint8_t PaletteMapper::nearest(std::uint32_t rgb) {
    std::uint16_t& known = known_[rgb];
    if (known == 0) {
        const int r = static_cast<int>(rgb >> 16), g = static_cast<int>((rgb >> 8) & 255),
                  b = static_cast<int>(rgb & 255);
        int best = 0, bestDistance = 1 << 30;
        for (std::size_t k = 0; k < palette_.size(); ++k) {
            const int dr = r - palette_[k][0], dg = g - palette_[k][1], db = b - palette_[k][2];
            const int d = dr * dr + dg * dg + db * db;
            if (d < bestDistance) {
                bestDistance = d;
                best = static_cast<int>(k);
            }
        }
        known = static_cast<std::uint16_t>(best + 1);
    }
    return static_cast<std::uint8_t>(known - 1);
}

std::vector<std::uint8_t> PaletteMapper::map(const Image& frame, float dithering) {
    const int width = frame.width(), height = frame.height();
    const std::vector<std::uint8_t>& rgba = frame.bytes();
    std::vector<std::uint8_t> indices(static_cast<std::size_t>(width) * height);
    // The error carried into this row and the next, three channels a pixel, with a pixel of
    // margin on either side so the edges need no test.
    const std::size_t stride = (static_cast<std::size_t>(width) + 2) * 3;
    std::vector<float> here(stride, 0.0f), below(stride, 0.0f);
    const float scale = std::clamp(dithering, 0.0f, 1.0f);
    for (int y = 0; y < height; ++y) {
        // Serpentine: odd rows run right to left, so the error does not drift one way.
        const bool forward = y % 2 == 0;
        const int step = forward ? 1 : -1;
        for (int i = 0; i < width; ++i) {
            const int x = forward ? i : width - 1 - i;
            const std::size_t pixel = static_cast<std::size_t>(y) * width + x;
            const std::size_t at = (static_cast<std::size_t>(x) + 1) * 3;
            std::array<float, 3> wanted{};
            std::uint32_t key = 0;
            for (int c = 0; c < 3; ++c) {
                wanted[c] = std::clamp(rgba[pixel * 4 + c] + here[at + c], 0.0f, 255.0f);
                key = (key << 8) | static_cast<std::uint32_t>(std::lround(wanted[c]));
            }
            const std::uint8_t index = nearest(key);
            indices[pixel] = index;
            const auto ahead = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(at) + 3 * step);
            const auto behind =
                static_cast<std::size_t>(static_cast<std::ptrdiff_t>(at) - 3 * step);
            for (int c = 0; c < 3; ++c) {
                const float error = (wanted[c] - palette_[index][c]) * scale;
                here[ahead + c] += error * (7.0f / 16.0f);
                below[behind + c] += error * (3.0f / 16.0f);
                below[at + c] += error * (5.0f / 16.0f);
                below[ahead + c] += error * (1.0f / 16.0f);
            }
        }
        std::swap(here, below);
        std::fill(below.begin(), below.end(), 0.0f);
    }
    return indices;
}

} // namespace shadelab::io
