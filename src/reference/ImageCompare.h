// SPDX-License-Identifier: MIT
#pragma once
// Compares a GPU image with the reference on interior pixels only: those whose 3x3
// neighbourhood shows one object, so rasterisation rules at silhouettes cannot count.

#include <string>

#include "reference/ReferenceRenderer.h"

namespace shadelab::reference {

struct Comparison {
    std::size_t interiorPixels = 0;
    std::size_t withinTolerance = 0; // max channel difference <= tolerance
    int maxDifference = 0;           // over interior pixels, in 1/255 steps
    double fractionWithin() const {
        return interiorPixels == 0 ? 0.0 : static_cast<double>(withinTolerance) / interiorPixels;
    }
    std::string summary() const;
};

Comparison compareInterior(const io::Image& gpu, const ReferenceImage& reference,
                           int tolerance = 2);

// The same on the sky: pixels whose 3x3 neighbourhood shows no object at all.
Comparison compareBackground(const io::Image& gpu, const ReferenceImage& reference,
                             int tolerance = 2);

// Whether pixel (x, y) and its 8 neighbours all show the same object (not the background),
// and the pixel is not a flat-shaded one on a triangle edge (ReferenceImage::edgeAmbiguous)
// nor in the band around a shadow boundary (ReferenceImage::nearShadowBoundary).
bool isInterior(const ReferenceImage& reference, int x, int y);

} // namespace shadelab::reference
