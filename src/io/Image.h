// SPDX-License-Identifier: MIT
#pragma once
// An 8-bit RGBA image, row 0 at the top, as PNG stores it.

#include <cstdint>
#include <vector>

namespace shadelab::io {

struct Rgba {
    std::uint8_t r = 0, g = 0, b = 0, a = 255;
    bool operator==(const Rgba&) const = default;
};

class Image {
public:
    Image() = default;
    Image(int width, int height, Rgba fill = {});
    Image(int width, int height, std::vector<std::uint8_t> rgba);

    int width() const { return width_; }
    int height() const { return height_; }
    Rgba at(int x, int y) const;
    void set(int x, int y, Rgba color);
    const std::vector<std::uint8_t>& bytes() const { return rgba_; }

    // Copies `source` with its top-left corner at (x, y), clipped to this image.
    void blit(const Image& source, int x, int y);

private:
    int width_ = 0;
    int height_ = 0;
    std::vector<std::uint8_t> rgba_;
};

} // namespace shadelab::io
