// SPDX-License-Identifier: MIT
#pragma once
// Transparency on the GPU (docs/lighting.md, "Transparency"): which alpha variant a program
// compiles (ShaderVariant::alpha), its #defines for shaders/alpha.glsl, and the GL state of
// the blended pass. An opaque material's variant is 0, which compiles what it always did.

#include <cstdint>
#include <string>

#include "gl/RenderState.h"
#include "lighting/Material.h"

namespace shadelab::render {

namespace alphaVariant {
inline constexpr std::uint8_t opaque = 0;
inline constexpr std::uint8_t blend = 1;
inline constexpr std::uint8_t mask = 2;
} // namespace alphaVariant

std::uint8_t alphaVariantOf(const lighting::Material& material);

// ALPHA_BLEND or ALPHA_MASK, and ALPHA_TRANSMITS for a blended model that reads Strauss's
// transparency; empty for opaque.
std::string alphaDefines(std::uint8_t alpha, lighting::ModelId model);

// The blended pass's state: premultiplied blending, no depth writes (the depth test stays, as
// the opaque pass had it), and one side of the faces culled. Back faces first, then front
// faces, for each object: a closed blended solid shows its far side through its near one.
// `mirrored`: the model matrix turns the winding round.
gl::RenderState blendedState(bool depthTest, bool seamlessCubeMaps, bool mirrored, bool backFaces);

} // namespace shadelab::render
