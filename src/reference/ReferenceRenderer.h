// SPDX-License-Identifier: MIT
#pragma once
// The CPU reference renderer. For every pixel it casts a ray through the pixel centre, finds
// the nearest of the same triangles the GPU draws, interpolates with that triangle's
// barycentrics at the hit point (which are the perspective-correct ones), and evaluates
// LIGHTING.md in double precision. Flat and Gouraud shading are evaluated where the GPU
// evaluates them: at the centroid with the face normal, and at the vertices.

#include <cstdint>
#include <vector>

#include "io/Image.h"
#include "scene/Scene.h"

namespace shadelab::reference {

struct ReferenceImage {
    io::Image image;
    // Per pixel, the index of the object seen there, or -1 for the background.
    std::vector<int> objectIds;
    // Per pixel: flat-shaded, with its centre within flatEdgeMargin of an edge of its triangle,
    // and that triangle reaches outside the viewport, so the GPU clipped it.
    std::vector<bool> edgeAmbiguous;
    // Per pixel, bit k: shadow-casting light k is blocked at the point seen there (exact
    // shadow rays; all 0 in a scene where no light casts shadows).
    std::vector<std::uint8_t> shadowed;
    // Per pixel: within shadowBandPixels of a change of `shadowed`, where a filtered shadow
    // map may differ from the exact rule, so it is not compared (ImageCompare).
    std::vector<bool> nearShadowBoundary;
    // Per pixel, which blended layers were composed there (BlendLayers.h); empty in a scene
    // without blended objects. Comparisons skip the pixels where it changes.
    std::vector<std::uint64_t> layerKeys;
    int objectAt(int x, int y) const {
        return objectIds[static_cast<std::size_t>(y * image.width() + x)];
    }
};

// 1/64 pixel: four times the GPU's 1/256-pixel vertex snap, so a snapped or clipped edge
// cannot move past it.
inline constexpr double flatEdgeMargin = 1.0 / 64.0;

// The band around every shadow boundary that comparisons leave out: the pixels at most this
// many pixels (Chebyshev distance) from a pixel across the boundary, 2 * 2 + 2 = 6 pixels wide.
inline constexpr int shadowBandPixels = 2;

ReferenceImage renderReference(const scene::Scene& scene, scene::ImageSize size,
                               double timeSeconds = 0.0);

} // namespace shadelab::reference
