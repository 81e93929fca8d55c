// SPDX-License-Identifier: MIT
#pragma once
// The PNG back end for Drawing: anti-aliased strokes, rectangles and text onto io::Image.

#include "figures/Drawing.h"
#include "figures/Font.h"
#include "io/Image.h"

namespace shadelab::figures {

io::Image rasterise(const Drawing& drawing, const Font& font);

// Small painting helpers, shared with the grid and pitfalls layouts.
io::Rgba toRgba(Color color);
void fillRect(io::Image& image, int x, int y, int width, int height, Color color);
// A stroke of `width` pixels along the polyline, with round joins and ends. Each pixel's
// coverage comes from its distance to the nearest segment, so a joint is never painted twice.
void strokePolyline(io::Image& image, const Polyline& line);

} // namespace shadelab::figures
