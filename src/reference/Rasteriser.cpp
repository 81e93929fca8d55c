// SPDX-License-Identifier: MIT
#include "reference/Rasteriser.h"

namespace shadelab::reference {

ScreenVertex toWindow(const glm::vec4& clip, int width, int height) {
    ScreenVertex v;
    if (clip.w <= 1e-6f) {
        return v;
    }
    // The viewport transform in float, as the GPU computes it, then the subpixel snap.
    const float x = (clip.x / clip.w + 1.0f) * 0.5f * static_cast<float>(width);
    const float y = (clip.y / clip.w + 1.0f) * 0.5f * static_cast<float>(height);
    v.x = std::round(static_cast<double>(x) * 256.0) / 256.0;
    v.y = std::round(static_cast<double>(y) * 256.0) / 256.0;
    v.depth = 0.5 * (static_cast<double>(clip.z) / clip.w + 1.0);
    v.inverseW = 1.0 / static_cast<double>(clip.w);
    v.inFront = true;
    return v;
}

} // namespace shadelab::reference
