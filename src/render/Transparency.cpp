// SPDX-License-Identifier: MIT
#include "render/Transparency.h"

#include "lighting/Parameters.h"

namespace shadelab::render {

std::uint8_t alphaVariantOf(const lighting::Material& material) {
    switch (material.alphaMode) {
    case lighting::AlphaMode::Blend:
        return alphaVariant::blend;
    case lighting::AlphaMode::Mask:
        return alphaVariant::mask;
    case lighting::AlphaMode::Opaque:
        break;
    }
    return alphaVariant::opaque;
}

std::string alphaDefines(std::uint8_t alpha, lighting::ModelId model) {
    if (alpha == alphaVariant::mask) {
        return "#define ALPHA_MASK\n";
    }
    if (alpha != alphaVariant::blend) {
        return {};
    }
    std::string text = "#define ALPHA_BLEND\n";
    if (lighting::modelReads(model, "transparency")) {
        text += "#define ALPHA_TRANSMITS\n"; // Strauss: the surface transmits t
    }
    return text;
}

gl::RenderState blendedState(bool depthTest, bool seamlessCubeMaps, bool mirrored, bool backFaces) {
    gl::RenderState state;
    state.depthTest = depthTest;
    state.depthWrite = false;
    state.blend = gl::Blend::Premultiplied;
    state.cull = backFaces ? gl::Cull::Front : gl::Cull::Back;
    state.frontFace = mirrored ? gl::Winding::Clockwise : gl::Winding::CounterClockwise;
    state.seamlessCubeMaps = seamlessCubeMaps;
    return state;
}

} // namespace shadelab::render
