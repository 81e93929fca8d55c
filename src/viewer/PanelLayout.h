// SPDX-License-Identifier: MIT
#pragma once
// The panel's layout rules (docs/viewer.md, The panel), pure so they are tested without a
// window: a row of buttons wraps before a button that would not fit, so no label is clipped
// at any width, and the panel's first size follows the window and the text's scale.

#include <vector>

namespace shadelab::viewer {

// For buttons of these widths laid out left to right with `spacing` between them in rows
// `available` wide: whether each one starts a new row (the first always does).
std::vector<bool> wrapBefore(const std::vector<float>& widths, float available, float spacing);

struct PanelSize {
    float width = 0.0f, height = 0.0f;
};
// The panel's size when it first opens in a framebuffer of this size: 30 % of the width,
// between 280 and 440 pixels times the text scale (never wider than the window less a margin),
// and the height less the margins. The panel can be resized and folded from then on.
PanelSize initialPanelSize(int framebufferWidth, int framebufferHeight, float textScale);

} // namespace shadelab::viewer
