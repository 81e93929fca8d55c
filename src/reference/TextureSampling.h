// SPDX-License-Identifier: MIT
#pragma once
// Texture lookups for the CPU reference, in double: bilinear filtering of the base level, on
// colours decoded from sRGB to linear first, as GL does for an sRGB texture.
//
// That is GL_LINEAR magnification exactly. Where the GPU minifies (a texel smaller than a
// pixel) it blends mipmap levels instead, which this does not model: the tests that compare
// with the reference keep their textures magnified, so the two agree.

#include <array>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "io/Image.h"
#include "scene/Texture.h"

namespace shadelab::reference {

// The sRGB decode of one 8-bit value.
double srgbToLinear(std::uint8_t encoded);

// A material's texture at uv: (0, 0) is the image's bottom-left corner; wrapped and filtered
// as `sampling` says (nearest, or bilinear for the other filters, which agree when magnified).
glm::dvec3 sampleSurface(const io::Image& image, const glm::dvec2& uv,
                         const scene::Sampling& sampling = {});
// The same for a data map (normal, roughness, occlusion): texel bytes / 255, no sRGB decode.
glm::dvec3 sampleData(const io::Image& image, const glm::dvec2& uv,
                      const scene::Sampling& sampling);
// A colour texture's alpha at uv, filtered as sampleSurface filters colour: linear, never
// sRGB-decoded (GL_SRGB8_ALPHA8 decodes only rgb).
double sampleAlpha(const io::Image& image, const glm::dvec2& uv, const scene::Sampling& sampling);
// An equirectangular sky at uv: repeat around in u, clamped at the poles in v.
glm::dvec3 sampleDome(const io::Image& image, const glm::dvec2& uv);
// A cube map in direction d, with GL's face selection and per-face coordinates, clamped at the
// face's edges. Faces in GL's order +x, -x, +y, -y, +z, -z; a face's row 0 is its t = 0.
glm::dvec3 sampleCube(const std::array<const io::Image*, 6>& faces, const glm::dvec3& d);

// The sky of SCENE_FORMAT.md in unit direction d, linear and unclamped.
glm::dvec3 skyColor(const scene::Sky& sky, const glm::dvec3& d);

} // namespace shadelab::reference
