// SPDX-License-Identifier: MIT
#include "render/ShadowBlock.h"

namespace shadelab::render {

ShadowsBlock packShadows(const std::vector<ShadowSlot>& slots, const scene::ShadowMaps& maps) {
    ShadowsBlock block{};
    for (glm::ivec4& light : block.ofLight) {
        light = glm::ivec4(-1);
    }
    for (std::size_t s = 0; s < slots.size() && s < maxShadowLights; ++s) {
        const ShadowSlot& slot = slots[s];
        for (std::size_t v = 0; v < slot.views.size(); ++v) {
            block.matrix[static_cast<std::size_t>(slot.firstLayer) + v] = slot.views[v].matrix;
        }
        block.ofLight[static_cast<std::size_t>(slot.light)].x = static_cast<int>(s);
        const ShadowView& first = slot.views.front();
        block.bias[s] = {slot.normalOffsetTexels, first.texelWorld, 0.0f, 0.0f};
        block.lightPosition[s] = slot.type == scene::LightType::Directional
                                     ? glm::vec4(-glm::normalize(slot.direction), 0.0f)
                                     : glm::vec4(slot.position, 1.0f);
    }
    block.filter = {maps.radius, 1.0f / static_cast<float>(maps.size), 0.0f, 0.0f};
    return block;
}

} // namespace shadelab::render
