// SPDX-License-Identifier: MIT
#pragma once
// What the SHADOWS variant's GLSL is compiled for: how many shadow slots the scene has, the
// kind of map each reads, and the PCF grid's side. shaders/shadows.glsl reads them as
// constants, so its loops unroll and each slot's code is that of its kind alone: llvmpipe runs
// every side of a branch under a mask, and a lookup written for all kinds cost the forest's one
// orthographic map the perspective and cube code too (docs/performance.md, "Cheaper lookups").
// The values in the Shadows block still say which layers and matrices a slot uses.

#include <array>
#include <compare>
#include <cstdint>
#include <string>
#include <vector>

#include "render/ShadowBlock.h"

namespace shadelab::render {

enum class ShadowKind : std::uint8_t {
    Orthographic, // a directional light: one layer, w = 1, one texel size everywhere
    Perspective,  // a spot: one layer, divided by w, texels grow with distance
    Cube,         // a point light: six layers, the face chosen per fragment
};

struct ShadowLayout {
    std::uint8_t slots = 0; // 0: no light casts shadows, and no SHADOWS variant
    std::array<ShadowKind, maxShadowLights> kinds{};
    std::uint8_t taps = 1; // the side k of the k x k grid of bilinear comparisons

    bool any() const { return slots > 0; }
    auto operator<=>(const ShadowLayout&) const = default;
};

// The grid's side for a filter: 1 for a hard map or a radius of 0, else max(2, ceil(radius)),
// so that neighbouring taps are at most 2 texels apart and their bilinear footprints meet.
int shadowTapsFor(const scene::ShadowMaps& maps);

ShadowLayout shadowLayoutOf(const std::vector<ShadowSlot>& slots, const scene::ShadowMaps& maps);

// The #defines shaders/shadows.glsl is compiled with: SHADOW_SLOT_COUNT, SHADOW_KINDS and
// SHADOW_TAPS.
std::string shadowLayoutDefines(const ShadowLayout& layout);

} // namespace shadelab::render
