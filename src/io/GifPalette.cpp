// SPDX-License-Identifier: MIT
// The colours of an animated GIF: a histogram of every frame, a variance-based median cut of
// the colour cube, then k-means (see GifPalette.h; docs/animate.md measures the result).

#include "io/GifPalette.h"

#include <algorithm>
#include <cmath>

namespace shadelab::io {
namespace {

constexpr int binsPerChannel = 1 << PaletteHistogram::binBits;
constexpr int binShift = 8 - PaletteHistogram::binBits;

// A non-empty bin: its mean colour and how many pixels it holds.
struct Item {
    std::array<double, 3> mean{};
    double weight = 0.0;
};

// The sums over a run of items that the squared error of their mean needs.
struct Sums {
    double weight = 0.0;
    std::array<double, 3> sum{};
    std::array<double, 3> squares{};

    void add(const Item& item, double sign = 1.0) {
        weight += sign * item.weight;
        for (int c = 0; c < 3; ++c) {
            sum[c] += sign * item.weight * item.mean[c];
            squares[c] += sign * item.weight * item.mean[c] * item.mean[c];
        }
    }
    double errorOf(int c) const { return weight > 0.0 ? squares[c] - sum[c] * sum[c] / weight : 0; }
    double error() const { return errorOf(0) + errorOf(1) + errorOf(2); }
};

struct Box {
    std::size_t begin = 0, end = 0;
    Sums sums;
};

Sums sumsOf(const std::vector<Item>& items, std::size_t begin, std::size_t end) {
    Sums s;
    for (std::size_t i = begin; i < end; ++i) {
        s.add(items[i]);
    }
    return s;
}

// Splits `box` along its most spread channel at the plane that leaves the least squared error
// in the two halves; `items` is reordered within the box.
std::pair<Box, Box> split(std::vector<Item>& items, const Box& box) {
    int axis = 0;
    for (int c = 1; c < 3; ++c) {
        axis = box.sums.errorOf(c) > box.sums.errorOf(axis) ? c : axis;
    }
    const auto first = items.begin() + static_cast<std::ptrdiff_t>(box.begin);
    const auto last = items.begin() + static_cast<std::ptrdiff_t>(box.end);
    std::sort(first, last,
              [axis](const Item& a, const Item& b) { return a.mean[axis] < b.mean[axis]; });
    Sums left;
    std::size_t best = box.begin + 1;
    double bestError = -1.0;
    for (std::size_t i = box.begin; i + 1 < box.end; ++i) {
        left.add(items[i]);
        Sums right = box.sums;
        right.weight -= left.weight;
        for (int c = 0; c < 3; ++c) {
            right.sum[c] -= left.sum[c];
            right.squares[c] -= left.squares[c];
        }
        const double error = left.error() + right.error();
        if (bestError < 0.0 || error < bestError) {
            bestError = error;
            best = i + 1;
        }
    }
    return {Box{box.begin, best, sumsOf(items, box.begin, best)},
            Box{best, box.end, sumsOf(items, best, box.end)}};
}

double distance2(const std::array<double, 3>& a, const std::array<double, 3>& b) {
    const double dr = a[0] - b[0], dg = a[1] - b[1], db = a[2] - b[2];
    return dr * dr + dg * dg + db * db;
}

// Lloyd's rounds over the bins: each entry moves to the mean of the colours nearest it.
void refine(const std::vector<Item>& items, std::vector<std::array<double, 3>>& centres) {
    constexpr int rounds = 4;
    for (int round = 0; round < rounds; ++round) {
        std::vector<Item> next(centres.size());
        for (const Item& item : items) {
            std::size_t nearest = 0;
            double best = distance2(item.mean, centres[0]);
            for (std::size_t k = 1; k < centres.size(); ++k) {
                const double d = distance2(item.mean, centres[k]);
                if (d < best) {
                    best = d;
                    nearest = k;
                }
            }
            next[nearest].weight += item.weight;
            for (int c = 0; c < 3; ++c) {
                next[nearest].mean[c] += item.weight * item.mean[c];
            }
        }
        for (std::size_t k = 0; k < centres.size(); ++k) {
            if (next[k].weight > 0.0) {
                for (int c = 0; c < 3; ++c) {
                    centres[k][c] = next[k].mean[c] / next[k].weight;
                }
            }
        }
    }
}

} // namespace

PaletteHistogram::PaletteHistogram()
    : bins_(static_cast<std::size_t>(binsPerChannel) * binsPerChannel * binsPerChannel) {}

void PaletteHistogram::add(const Image& frame) {
    const std::vector<std::uint8_t>& rgba = frame.bytes();
    std::uint32_t lastKey = 0xffffffffu;
    for (std::size_t i = 0; i + 3 < rgba.size(); i += 4) {
        const std::uint8_t r = rgba[i], g = rgba[i + 1], b = rgba[i + 2];
        Bin& bin = bins_[(static_cast<std::size_t>(r >> binShift) * binsPerChannel +
                          static_cast<std::size_t>(g >> binShift)) *
                             binsPerChannel +
                         static_cast<std::size_t>(b >> binShift)];
        ++bin.count;
        bin.sum[0] += r;
        bin.sum[1] += g;
        bin.sum[2] += b;
        const std::uint32_t key = (std::uint32_t{r} << 16) | (std::uint32_t{g} << 8) | b;
        if (overflowed_ || key == lastKey) {
            continue;
        }
        lastKey = key;
        const auto at = std::lower_bound(exactKeys_.begin(), exactKeys_.end(), key);
        if (at != exactKeys_.end() && *at == key) {
            continue;
        }
        if (exactKeys_.size() == exactLimit) {
            overflowed_ = true;
            exactKeys_.clear();
            exact_.clear();
            continue;
        }
        exactKeys_.insert(at, key);
        exact_.push_back({r, g, b});
    }
}

std::vector<PaletteColor> choosePalette(const PaletteHistogram& histogram, int maxColors) {
    maxColors = std::clamp(maxColors, 2, 256);
    if (!histogram.overflowed() && !histogram.exactColors().empty() &&
        histogram.exactColors().size() <= static_cast<std::size_t>(maxColors)) {
        return histogram.exactColors();
    }
    std::vector<Item> items;
    for (const PaletteHistogram::Bin& bin : histogram.bins()) {
        if (bin.count > 0) {
            const double n = static_cast<double>(bin.count);
            items.push_back({{bin.sum[0] / n, bin.sum[1] / n, bin.sum[2] / n}, n});
        }
    }
    if (items.empty()) {
        return {PaletteColor{0, 0, 0}};
    }
    std::vector<Box> boxes{Box{0, items.size(), sumsOf(items, 0, items.size())}};
    while (boxes.size() < static_cast<std::size_t>(maxColors)) {
        std::size_t widest = boxes.size();
        for (std::size_t i = 0; i < boxes.size(); ++i) {
            if (boxes[i].end - boxes[i].begin > 1 &&
                (widest == boxes.size() || boxes[i].sums.error() > boxes[widest].sums.error())) {
                widest = i;
            }
        }
        if (widest == boxes.size() || boxes[widest].sums.error() <= 0.0) {
            break;
        }
        auto [low, high] = split(items, boxes[widest]);
        boxes[widest] = low;
        boxes.push_back(high);
    }
    std::vector<std::array<double, 3>> centres;
    for (const Box& box : boxes) {
        centres.push_back({box.sums.sum[0] / box.sums.weight, box.sums.sum[1] / box.sums.weight,
                           box.sums.sum[2] / box.sums.weight});
    }
    refine(items, centres);
    std::vector<PaletteColor> palette;
    for (const auto& c : centres) {
        const auto channel = [](double v) {
            return static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L));
        };
        const PaletteColor color{channel(c[0]), channel(c[1]), channel(c[2])};
        // Two boxes can round to one colour; an entry twice would only waste one.
        if (std::find(palette.begin(), palette.end(), color) == palette.end()) {
            palette.push_back(color);
        }
    }
    return palette;
}

} // namespace shadelab::io
