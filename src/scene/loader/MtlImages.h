// SPDX-License-Identifier: MIT
#pragma once
// The images an MTL's maps need made from the ones they name, where the MTL means something
// other than shadelab's maps read (docs/scene-format.md, "OBJ maps"): a scalar map's channel
// as a grey image, a height (bump) map as tangent-space normals, and map_d's opacity as the
// colour texture's alpha. Pure image work on stored 8-bit values, no file access.

#include "io/Image.h"

namespace shadelab::scene::loader {

// The stored value of `channel` (-imfchan: 'r', 'g', 'b', 'm' the alpha, 'l' the luminance
// 0.2126 r + 0.7152 g + 0.0722 b, rounded) at one texel.
std::uint8_t channelOf(io::Rgba texel, char channel);

// Whether every texel has r = g = b: a grey image, which a bump statement takes for a height map.
bool isGrey(const io::Image& image);
// Whether any texel's alpha is below 255.
bool hasAlpha(const io::Image& image);

// `channel` of each texel as a grey, opaque image.
io::Image greyOf(const io::Image& image, char channel);

// The height field h = channel / 255 as normals n = normalize(-dh/dx, -dh/dy, 1), x along u and
// y along v (up the image), with central differences in texel units; beyond the edges the image
// repeats, or with `clamp` its edge texels stretch. Written as rgb = (n + 1) / 2.
io::Image normalsFromHeights(const io::Image& heights, char channel, bool clamp);

// `colour` with its alpha replaced by `channel` of `alpha`, sampled bilinearly at each texel's
// centre where the two sizes differ (repeating, or clamped with `clamp`).
io::Image withAlpha(const io::Image& colour, const io::Image& alpha, char channel, bool clamp);

} // namespace shadelab::scene::loader
