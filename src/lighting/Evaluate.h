#pragma once
// C = A + sum over lights of att * Li (.) c(L), then clamp(C, 0, 1): LIGHTING.md in double.

#include <span>

#include "lighting/Frame.h"
#include "lighting/Material.h"

namespace shadelab::lighting {

// Everything but L of a Frame; `lights` gives one L and att * Li per light.
struct SurfacePoint {
    glm::dvec3 N, T, B, V;
};

// The tangent frame of SCENE_FORMAT.md at a point with unit normal N: the tangent
// orthogonalised against N (with the mesh rule's fallback where it is parallel to N), and
// B = cross(N, T). Mirrors makeFrame() in shaders/lighting.glsl.
SurfacePoint makeSurfacePoint(const glm::dvec3& N, const glm::dvec3& tangent, const glm::dvec3& V);

// Unclamped C. `constant` returns rd and ignores lights and ambient.
glm::dvec3 evaluate(const Material& material, const SurfacePoint& point,
                    std::span<const LightSample> lights, const glm::dvec3& ambientIntensity);

// clamp(C, 0, 1), then optionally the sRGB transfer function.
glm::dvec3 toDisplay(const glm::dvec3& color, bool srgb);

} // namespace shadelab::lighting
