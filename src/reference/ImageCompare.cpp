// SPDX-License-Identifier: MIT
#include "reference/ImageCompare.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace shadelab::reference {

bool isInterior(const ReferenceImage& reference, int x, int y) {
    const int id = reference.objectAt(x, y);
    if (id < 0 ||
        reference.edgeAmbiguous[static_cast<std::size_t>(y * reference.image.width() + x)] ||
        reference.nearShadowBoundary[static_cast<std::size_t>(y * reference.image.width() + x)] ||
        x == 0 || y == 0 || x + 1 >= reference.image.width() || y + 1 >= reference.image.height()) {
        return false;
    }
    for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
            if (reference.objectAt(x + dx, y + dy) != id) {
                return false;
            }
            const auto at = [&](int px, int py) {
                return reference
                    .layerKeys[static_cast<std::size_t>(py * reference.image.width() + px)];
            };
            if (!reference.layerKeys.empty() && at(x + dx, y + dy) != at(x, y)) {
                return false; // a blended layer starts or ends here
            }
        }
    }
    return true;
}

namespace {

bool isOpenSky(const ReferenceImage& reference, int x, int y) {
    for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
            const int nx = x + dx, ny = y + dy;
            if (nx < 0 || ny < 0 || nx >= reference.image.width() ||
                ny >= reference.image.height() || reference.objectAt(nx, ny) >= 0) {
                return false;
            }
        }
    }
    return true;
}

// Compares the pixels `counts` selects.
template <typename Select>
Comparison compareWhere(const io::Image& gpu, const ReferenceImage& reference, int tolerance,
                        const Select& counts) {
    if (gpu.width() != reference.image.width() || gpu.height() != reference.image.height()) {
        throw std::invalid_argument("compareInterior: the images differ in size");
    }
    Comparison result;
    for (int y = 0; y < gpu.height(); ++y) {
        for (int x = 0; x < gpu.width(); ++x) {
            if (!counts(reference, x, y)) {
                continue;
            }
            const io::Rgba a = gpu.at(x, y), b = reference.image.at(x, y);
            const int difference =
                std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
            ++result.interiorPixels;
            result.withinTolerance += difference <= tolerance ? 1 : 0;
            result.maxDifference = std::max(result.maxDifference, difference);
        }
    }
    return result;
}

} // namespace

Comparison compareInterior(const io::Image& gpu, const ReferenceImage& reference, int tolerance) {
    return compareWhere(gpu, reference, tolerance, isInterior);
}

Comparison compareBackground(const io::Image& gpu, const ReferenceImage& reference, int tolerance) {
    return compareWhere(gpu, reference, tolerance, isOpenSky);
}

std::string Comparison::summary() const {
    char text[160];
    std::snprintf(text, sizeof text, "%zu interior pixels, %.3f%% within tolerance, max %d/255",
                  interiorPixels, 100.0 * fractionWithin(), maxDifference);
    return text;
}

} // namespace shadelab::reference
