// SPDX-License-Identifier: MIT
#pragma once
// The driver's size limits, asked once a context exists.

namespace shadelab::gl {

struct Limits {
    int maxRenderbufferSize;
    int maxViewportWidth;
    int maxViewportHeight;
};

Limits queryLimits();

// Throws std::invalid_argument naming the limit and the fix when WxH cannot be rendered.
void checkImageSize(int width, int height);

} // namespace shadelab::gl
