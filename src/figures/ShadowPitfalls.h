// SPDX-License-Identifier: MIT
#pragma once
// The shadow-map mistakes (h)-(l) of `shadelab pitfalls`, each rendered for real beside the
// same scene done right: acne with no bias, peter-panning with too much, a 128² map beside a
// 2048² one, hard beside PCF, and the sun's map swimming without texel snapping.

#include <vector>

#include "figures/Pitfalls.h"

namespace shadelab::figures {

// Renders the five; the renderer's shadow tuning is back to its defaults afterwards, also
// when a render throws.
std::vector<PitfallFigure> renderShadowPitfalls(render::Renderer& renderer, const Font& font,
                                                scene::ImageSize panelSize, int samples);

} // namespace shadelab::figures
