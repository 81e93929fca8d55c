// SPDX-License-Identifier: MIT
#pragma once
// The lecture's cos^h figure: Phong's specular falloff against the angle between R and V.

#include <cstddef>
#include <vector>

#include "figures/Drawing.h"

namespace shadelab::figures {

inline const std::vector<double> defaultExponents{1, 2, 4, 8, 16, 32, 64, 128};
inline constexpr std::size_t maxCurves = 10; // more would not fit the legend or the palette

// cos^h over -90..90 degrees, one curve per exponent, with axes, grid and a legend.
Drawing shininessPlot(const std::vector<double>& exponents);

} // namespace shadelab::figures
