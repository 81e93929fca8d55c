// SPDX-License-Identifier: MIT
#pragma once
// Pitfall (m) of `shadelab pitfalls`: a checker ground at a grazing angle under the three
// filters a texture may ask for, side by side: nearest (the mistake: moire), trilinear (the
// default, for reference: the distance blurs to grey) and 16x anisotropic (the fix: sharp
// further out). The texture's "filter" key is all that
// changes between the panels.

#include "figures/Pitfalls.h"

namespace shadelab::figures {

PitfallFigure renderFilterPitfall(render::Renderer& renderer, const Font& font,
                                  scene::ImageSize panelSize, int samples);

} // namespace shadelab::figures
