// SPDX-License-Identifier: MIT
// gif-banding: how much a GIF's palette bands a gradient (docs/animate.md, "The GIF").
//
//   gif-banding TRUE.png SHOWN.png [X0 Y0 X1 Y1]
//       compares SHOWN (a GIF's frame, decoded) with the true-colour frame over a region
//       (default the whole picture): the mean and largest error of each channel, the same
//       after a 9x9 box blur of both (banding survives the blur, dithering's fine pattern does
//       not), and, down the region's middle column, the distinct colours and the longest run of
//       one colour (a band's height) beside the true frame's.
//   gif-banding --giflib TRUE.png OUT.png [--dither]
//       OUT is TRUE through giflib's own quantiser (GifQuantizeBuffer, a median cut over 15-bit
//       colour) mapped as giflib maps it, or with --dither onto its palette with our
//       Floyd-Steinberg (io/GifPalette.h): the alternative the docs measure.

#include <gif_lib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <string>
#include <vector>

#include "io/GifPalette.h"
#include "io/PngFile.h"

namespace {

using shadelab::io::Image;
using shadelab::io::Rgba;

struct Region {
    int x0, y0, x1, y1;
};

double channel(const Rgba& p, int c) {
    return c == 0 ? p.r : c == 1 ? p.g : p.b;
}

// The 9x9 box mean of channel c around (x, y), clipped to the region.
double blurred(const Image& image, const Region& r, int x, int y, int c) {
    double sum = 0.0;
    int n = 0;
    for (int dy = -4; dy <= 4; ++dy) {
        for (int dx = -4; dx <= 4; ++dx) {
            const int u = x + dx, v = y + dy;
            if (u >= r.x0 && u < r.x1 && v >= r.y0 && v < r.y1) {
                sum += channel(image.at(u, v), c);
                ++n;
            }
        }
    }
    return sum / n;
}

struct Column {
    std::size_t distinct = 0;
    int longestRun = 0;
};

Column columnOf(const Image& image, const Region& r) {
    const int x = (r.x0 + r.x1) / 2;
    std::set<unsigned> colours;
    Column column;
    int run = 0;
    for (int y = r.y0; y < r.y1; ++y) {
        const Rgba p = image.at(x, y);
        colours.insert((unsigned{p.r} << 16) | (unsigned{p.g} << 8) | p.b);
        run = y > r.y0 && image.at(x, y - 1) == p ? run + 1 : 1;
        column.longestRun = std::max(column.longestRun, run);
    }
    column.distinct = colours.size();
    return column;
}

int compare(const Image& truth, const Image& shown, const Region& r) {
    double sum = 0.0, largest = 0.0, blurSum = 0.0, blurLargest = 0.0;
    long long count = 0;
    for (int y = r.y0; y < r.y1; ++y) {
        for (int x = r.x0; x < r.x1; ++x) {
            for (int c = 0; c < 3; ++c) {
                const double e = std::abs(channel(truth.at(x, y), c) - channel(shown.at(x, y), c));
                const double b = std::abs(blurred(truth, r, x, y, c) - blurred(shown, r, x, y, c));
                sum += e;
                largest = std::max(largest, e);
                blurSum += b;
                blurLargest = std::max(blurLargest, b);
                ++count;
            }
        }
    }
    const Column t = columnOf(truth, r), s = columnOf(shown, r);
    std::printf("region %d,%d-%d,%d: error mean %.2f max %.0f; 9x9-blurred mean %.2f max %.2f "
                "(1/255); middle column: %zu colours, longest run %d px (true frame: %zu, %d px)\n",
                r.x0, r.y0, r.x1, r.y1, sum / count, largest, blurSum / count, blurLargest,
                s.distinct, s.longestRun, t.distinct, t.longestRun);
    return 0;
}

int giflib(const Image& truth, const std::string& out, bool dither) {
    const auto n = static_cast<std::size_t>(truth.width()) * truth.height();
    std::vector<GifByteType> r(n), g(n), b(n), indices(n);
    for (std::size_t i = 0; i < n; ++i) {
        r[i] = truth.bytes()[i * 4];
        g[i] = truth.bytes()[i * 4 + 1];
        b[i] = truth.bytes()[i * 4 + 2];
    }
    int size = 256;
    std::vector<GifColorType> map(256);
    if (GifQuantizeBuffer(static_cast<unsigned>(truth.width()),
                          static_cast<unsigned>(truth.height()), &size, r.data(), g.data(),
                          b.data(), indices.data(), map.data()) != GIF_OK) {
        std::fprintf(stderr, "gif-banding: GifQuantizeBuffer failed\n");
        return 1;
    }
    std::vector<shadelab::io::PaletteColor> palette;
    for (int i = 0; i < size; ++i) {
        palette.push_back({map[i].Red, map[i].Green, map[i].Blue});
    }
    if (dither) {
        shadelab::io::PaletteMapper mapper(palette);
        indices = mapper.map(truth, 1.0f);
    }
    Image shown(truth.width(), truth.height());
    for (std::size_t i = 0; i < n; ++i) {
        const auto& c = palette[indices[i]];
        shown.set(static_cast<int>(i % truth.width()), static_cast<int>(i / truth.width()),
                  {c[0], c[1], c[2], 255});
    }
    shadelab::io::writePng(out, shown);
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    const std::vector<std::string> args(argv + 1, argv + argc);
    try {
        if (args.size() >= 3 && args[0] == "--giflib") {
            return giflib(shadelab::io::readPng(args[1]), args[2],
                          args.size() > 3 && args[3] == "--dither");
        }
        if (args.size() == 2 || args.size() == 6) {
            const Image truth = shadelab::io::readPng(args[0]);
            const Image shown = shadelab::io::readPng(args[1]);
            if (truth.width() != shown.width() || truth.height() != shown.height()) {
                std::fprintf(stderr, "gif-banding: the two pictures differ in size\n");
                return 1;
            }
            Region r{0, 0, truth.width(), truth.height()};
            if (args.size() == 6) {
                r = {std::atoi(args[2].c_str()), std::atoi(args[3].c_str()),
                     std::atoi(args[4].c_str()), std::atoi(args[5].c_str())};
            }
            return compare(truth, shown, r);
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "gif-banding: %s\n", e.what());
        return 1;
    }
    std::fprintf(stderr, "usage: gif-banding TRUE.png SHOWN.png [X0 Y0 X1 Y1]\n"
                         "       gif-banding --giflib TRUE.png OUT.png [--dither]\n");
    return 2;
}
