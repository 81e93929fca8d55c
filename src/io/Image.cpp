// SPDX-License-Identifier: MIT
#include "io/Image.h"

#include <stdexcept>

namespace shadelab::io {

Image::Image(int width, int height, Rgba fill)
    : width_(width), height_(height),
      rgba_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4) {
    for (std::size_t i = 0; i < rgba_.size(); i += 4) {
        rgba_[i] = fill.r;
        rgba_[i + 1] = fill.g;
        rgba_[i + 2] = fill.b;
        rgba_[i + 3] = fill.a;
    }
}

Image::Image(int width, int height, std::vector<std::uint8_t> rgba)
    : width_(width), height_(height), rgba_(std::move(rgba)) {
    if (rgba_.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4) {
        throw std::invalid_argument("image data does not match its size");
    }
}

Rgba Image::at(int x, int y) const {
    const std::size_t i = (static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
                           static_cast<std::size_t>(x)) *
                          4;
    return {rgba_[i], rgba_[i + 1], rgba_[i + 2], rgba_[i + 3]};
}

void Image::set(int x, int y, Rgba c) {
    const std::size_t i = (static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
                           static_cast<std::size_t>(x)) *
                          4;
    rgba_[i] = c.r;
    rgba_[i + 1] = c.g;
    rgba_[i + 2] = c.b;
    rgba_[i + 3] = c.a;
}

void Image::blit(const Image& source, int x0, int y0) {
    for (int y = 0; y < source.height(); ++y) {
        for (int x = 0; x < source.width(); ++x) {
            const int tx = x0 + x, ty = y0 + y;
            if (tx >= 0 && ty >= 0 && tx < width_ && ty < height_) {
                set(tx, ty, source.at(x, y));
            }
        }
    }
}

} // namespace shadelab::io
