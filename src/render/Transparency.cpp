// SPDX-License-Identifier: MIT
#include "render/Transparency.h"

#include "gl/Api.h"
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

BlendedPassState::BlendedPassState() {
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA); // the fragment is premultiplied (alpha.glsl)
    glDepthMask(GL_FALSE);
    glEnable(GL_CULL_FACE);
}

BlendedPassState::~BlendedPassState() {
    glDisable(GL_BLEND);
    glDepthMask(GL_TRUE);
    glDisable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);
}

void BlendedPassState::drawBackFaces(bool mirrored) {
    glFrontFace(mirrored ? GL_CW : GL_CCW);
    glCullFace(GL_FRONT);
}

void BlendedPassState::drawFrontFaces(bool mirrored) {
    glFrontFace(mirrored ? GL_CW : GL_CCW);
    glCullFace(GL_BACK);
}

} // namespace shadelab::render
