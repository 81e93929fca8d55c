// SPDX-License-Identifier: MIT
// The images made for an MTL's maps (see MtlImages.h).

#include "scene/loader/MtlImages.h"

#include <algorithm>
#include <cmath>

namespace shadelab::scene::loader {
namespace {

std::uint8_t toByte(double unit) {
    return static_cast<std::uint8_t>(std::lround(255.0 * std::clamp(unit, 0.0, 1.0)));
}

// A texel index beyond [0, size): repeated, or the edge's.
int wrapped(int i, int size, bool clamp) {
    if (clamp) {
        return std::clamp(i, 0, size - 1);
    }
    return ((i % size) + size) % size;
}

double valueAt(const io::Image& image, int x, int y, char channel, bool clamp) {
    return channelOf(image.at(wrapped(x, image.width(), clamp), wrapped(y, image.height(), clamp)),
                     channel) /
           255.0;
}

} // namespace

std::uint8_t channelOf(io::Rgba t, char channel) {
    switch (channel) {
    case 'r':
        return t.r;
    case 'g':
        return t.g;
    case 'b':
        return t.b;
    case 'm':
        return t.a;
    default: // 'l'
        return toByte((0.2126 * t.r + 0.7152 * t.g + 0.0722 * t.b) / 255.0);
    }
}

bool isGrey(const io::Image& image) {
    const std::vector<std::uint8_t>& b = image.bytes();
    for (std::size_t i = 0; i + 3 < b.size(); i += 4) {
        if (b[i] != b[i + 1] || b[i] != b[i + 2]) {
            return false;
        }
    }
    return true;
}

bool hasAlpha(const io::Image& image) {
    const std::vector<std::uint8_t>& b = image.bytes();
    for (std::size_t i = 3; i < b.size(); i += 4) {
        if (b[i] != 255) {
            return true;
        }
    }
    return false;
}

io::Image greyOf(const io::Image& image, char channel) {
    io::Image out(image.width(), image.height());
    for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width(); ++x) {
            const std::uint8_t v = channelOf(image.at(x, y), channel);
            out.set(x, y, {v, v, v, 255});
        }
    }
    return out;
}

io::Image normalsFromHeights(const io::Image& heights, char channel, bool clamp) {
    io::Image out(heights.width(), heights.height());
    for (int y = 0; y < heights.height(); ++y) {
        for (int x = 0; x < heights.width(); ++x) {
            const double du = (valueAt(heights, x + 1, y, channel, clamp) -
                               valueAt(heights, x - 1, y, channel, clamp)) /
                              2.0;
            // Row 0 is the image's top, and v grows upwards: the row above is +v.
            const double dv = (valueAt(heights, x, y - 1, channel, clamp) -
                               valueAt(heights, x, y + 1, channel, clamp)) /
                              2.0;
            const double length = std::sqrt(du * du + dv * dv + 1.0);
            out.set(x, y,
                    {toByte(0.5 - 0.5 * du / length), toByte(0.5 - 0.5 * dv / length),
                     toByte(0.5 + 0.5 / length), 255});
        }
    }
    return out;
}

io::Image withAlpha(const io::Image& colour, const io::Image& alpha, char channel, bool clamp) {
    io::Image out = colour;
    const bool sameSize = colour.width() == alpha.width() && colour.height() == alpha.height();
    for (int y = 0; y < colour.height(); ++y) {
        for (int x = 0; x < colour.width(); ++x) {
            io::Rgba texel = colour.at(x, y);
            if (sameSize) {
                texel.a = channelOf(alpha.at(x, y), channel);
            } else {
                // The colour texel's centre in the alpha image's texels, then bilinear.
                const double ax = (x + 0.5) * alpha.width() / colour.width() - 0.5;
                const double ay = (y + 0.5) * alpha.height() / colour.height() - 0.5;
                const int x0 = static_cast<int>(std::floor(ax)),
                          y0 = static_cast<int>(std::floor(ay));
                const double fx = ax - x0, fy = ay - y0;
                const double top = (1 - fx) * valueAt(alpha, x0, y0, channel, clamp) +
                                   fx * valueAt(alpha, x0 + 1, y0, channel, clamp);
                const double bottom = (1 - fx) * valueAt(alpha, x0, y0 + 1, channel, clamp) +
                                      fx * valueAt(alpha, x0 + 1, y0 + 1, channel, clamp);
                texel.a = toByte((1 - fy) * top + fy * bottom);
            }
            out.set(x, y, texel);
        }
    }
    return out;
}

} // namespace shadelab::scene::loader
