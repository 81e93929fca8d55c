// SPDX-License-Identifier: MIT
#pragma once
// Trees and bushes for a forest: a trunk and a canopy, different for every seed and the same
// for the same seed on every platform (std::mt19937's sequence is fixed by the standard; the
// distributions are our own, since the standard library's are not).
//
// Both stand on y = -1 with their trunk on the y axis and fit in [-1,1]^3, so
// [{"translate": [x, s, z]}, {"scale": s}] stands one of height 2s on the ground y = 0.
//
// Texture atlas: the trunk's uvs lie in the lower half of the image and the canopy's in the
// upper half, each 1/16 away from the middle and the edges so filtering never bleeds one into
// the other. One texture that is bark brown below v = 0.5 and leaf green above paints both.

#include <cstdint>

#include "geometry/MeshData.h"

namespace shadelab::geometry {

// The tessellation of a plant's part at a level of detail: `full` at 0, then halved, never
// below `least` (crowns' icosphere subdivisions lose one step a level instead).
int plantSlices(int full, int detail, int least);
int plantSubdivisions(int full, int detail);

// The v ranges of the atlas (u always spans [0, 1], around the part).
inline constexpr float trunkVMin = 1.0f / 16.0f, trunkVMax = 7.0f / 16.0f;
inline constexpr float canopyVMin = 9.0f / 16.0f, canopyVMax = 15.0f / 16.0f;

struct TreeDesc {
    std::uint32_t seed = 1; // picks the kind (broadleaf or conifer) and every proportion
    // 0 is full detail; 1 and 2 are the renderer's coarser levels, about a quarter of the
    // triangles each. The shape is the same: the random draws do not depend on it.
    int detail = 0;
    // The canopy as cut-out leaf cards (quads over each crown or cone, mapped onto the canopy
    // band of a leaf atlas with alpha, textures/plant-cards.png, drawn with alphaMode mask)
    // instead of solid crowns. The trunk, the crowns' places and sizes are the same tree's.
    bool leafCards = false;
};
// Height 2. A broadleaf tree has 3 or 4 lumpy crowns (320 triangles each) on a trunk; a conifer
// has 3 to 5 stacked cones. At most 1500 triangles.
MeshData makeTree(const TreeDesc& desc = {});

struct BushDesc {
    std::uint32_t seed = 1;
    int detail = 0; // as TreeDesc::detail
};
// A few short stems under a cluster of 3 to 5 lumpy crowns, wider than tall. At most 800
// triangles.
MeshData makeBush(const BushDesc& desc = {});

} // namespace shadelab::geometry
