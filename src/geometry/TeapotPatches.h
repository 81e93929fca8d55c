// SPDX-License-Identifier: MIT
#pragma once
// The Utah teapot's control data, in the compact form that stores one quarter of the rotational
// parts (rim, body, lid, bottom) and one half of the mirror-symmetric ones (handle, spout).
// Martin Newell's coordinates: z up, the spout towards +x, the handle towards -x.

#include <array>
#include <span>

namespace shadelab::geometry::teapot {

struct Patch {
    std::array<int, 16> points; // row by row, four control points to a row
    bool quarter;               // true: mirror in x and y (4 copies); false: in y only (2)
};

std::span<const Patch> patches();                      // 10 patches, 32 once mirrored
std::span<const std::array<float, 3>> controlPoints(); // 127 points

} // namespace shadelab::geometry::teapot
