// SPDX-License-Identifier: MIT
#include "render/ShadowLayout.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace shadelab::render {

int shadowTapsFor(const scene::ShadowMaps& maps) {
    if (maps.filter != scene::ShadowFilter::Pcf || maps.radius <= 0.0f) {
        return 1;
    }
    return std::max(2, static_cast<int>(std::ceil(maps.radius)));
}

ShadowLayout shadowLayoutOf(const std::vector<ShadowSlot>& slots, const scene::ShadowMaps& maps) {
    ShadowLayout layout;
    layout.slots = static_cast<std::uint8_t>(std::min(slots.size(), maxShadowLights));
    int layer = 0;
    for (std::size_t s = 0; s < layout.slots; ++s) {
        const ShadowSlot& slot = slots[s];
        // shaders/shadows.glsl finds a slot's first layer by counting its kinds' layers.
        if (slot.firstLayer != layer) {
            throw std::logic_error("shadow slot " + std::to_string(s) +
                                   " does not follow the layers of the slots before it");
        }
        layer += static_cast<int>(slot.views.size());
        layout.kinds[s] = slot.views.size() == 6           ? ShadowKind::Cube
                          : slot.views.front().perspective ? ShadowKind::Perspective
                                                           : ShadowKind::Orthographic;
    }
    layout.taps = static_cast<std::uint8_t>(shadowTapsFor(maps));
    return layout;
}

std::string shadowLayoutDefines(const ShadowLayout& layout) {
    std::string kinds;
    for (std::size_t s = 0; s < maxShadowLights; ++s) {
        kinds += (s == 0 ? "" : ", ") + std::to_string(static_cast<int>(layout.kinds[s]));
    }
    return "#define SHADOW_SLOT_COUNT " + std::to_string(layout.slots) + "\n" +
           "#define SHADOW_KINDS " + kinds + "\n" + "#define SHADOW_TAPS " +
           std::to_string(layout.taps) + "\n";
}

} // namespace shadelab::render
