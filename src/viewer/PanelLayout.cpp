// SPDX-License-Identifier: MIT
#include "viewer/PanelLayout.h"

#include <algorithm>

namespace shadelab::viewer {

std::vector<bool> wrapBefore(const std::vector<float>& widths, float available, float spacing) {
    std::vector<bool> wraps(widths.size(), false);
    float used = 0.0f;
    for (std::size_t i = 0; i < widths.size(); ++i) {
        if (i == 0 || used + spacing + widths[i] > available) {
            wraps[i] = true;
            used = widths[i];
        } else {
            used += spacing + widths[i];
        }
    }
    return wraps;
}

PanelSize initialPanelSize(int framebufferWidth, int framebufferHeight, float textScale) {
    constexpr float margin = 8.0f;
    const float scale = std::max(textScale, 0.5f);
    const float wanted =
        std::clamp(0.3f * static_cast<float>(framebufferWidth), 280.0f * scale, 440.0f * scale);
    const float room = std::max(static_cast<float>(framebufferWidth) - 2.0f * margin, 100.0f);
    return {std::min(wanted, room),
            std::max(static_cast<float>(framebufferHeight) - 2.0f * margin, 100.0f)};
}

} // namespace shadelab::viewer
