// SPDX-License-Identifier: MIT
#pragma once
// The colour of one pixel of a triangle, where each shading mode evaluates it (LIGHTING.md, in
// double): per pixel (Phong), at the vertices and interpolated (Gouraud), at the centroid with
// the face normal (flat); with a texture as C = t (.) K + S; with shadows, each shadow-casting
// light's term weighted by its exact visibility at the pixel (ShadowRays).

#include <cstdint>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "reference/ReferenceMistake.h"
#include "scene/Scene.h"

namespace shadelab::reference {

class ShadowRays;
class EnvironmentIntegrals;

// One vertex as the GPU's vertex stage sees it, in world space and double precision.
struct WorldVertex {
    glm::dvec3 position;
    glm::dvec3 normal;  // normalize(normalMatrix * n), as the vertex shader writes it
    glm::dvec3 tangent; // mat3(M) * t, not yet orthogonalised
    glm::dvec2 uv;      // times the material's uvScale, as the vertex stage passes it on
};

// A light as the reference evaluates it: in double, a flashlight already at the eye.
struct PlacedLight {
    scene::LightType type;
    glm::dvec3 position, direction, color, attenuation;
    double cosInner, cosOuter;
    int shadowSlot = -1; // its number among the shadow-casting lights, -1 when it casts none
};

struct LightingContext {
    std::vector<PlacedLight> lights; // only those switched on
    glm::dvec3 eye;
    glm::dvec3 ambient;
    const ShadowRays* shadows = nullptr; // null: no light casts shadows, the old rule exactly
    // The sky's light, ambient light as Ia is (docs/lighting.md, "Environment light"); null
    // where the scene has none switched on.
    const EnvironmentIntegrals* environment = nullptr;
    ReferenceMistake mistake{}; // none but for `shadelab grade`'s catalogue
    // The part of C drawn (lighting/Terms.h, docs/lighting.md "Term views"); emission is
    // the emissive part, and the unlit `constant` model's colour too.
    lighting::Term term = lighting::Term::All;
};

// The scene's lights with every flashlight placed at the camera: at the eye, pointing at the
// target, and every attached light on its object. Computed here from the camera and the
// world matrices themselves, not taken from the light set, which the renderer's Observer
// keeps current: the two ways must agree.
std::vector<PlacedLight> placeLights(const scene::Scene& scene,
                                     const std::vector<glm::mat4>& models);

struct ShadedPixel {
    glm::dvec3 color{0.0};    // unclamped
    glm::dvec3 emitted{0.0};  // added to the displayed colour, then clamped (MapShading.h)
    std::uint8_t blocked = 0; // bit k: shadow-casting light k is blocked at the pixel's point
};

// `b` holds the perspective-correct barycentrics of the pixel centre in triangle v.
ShadedPixel shadePixel(const LightingContext& ctx, const scene::SurfaceMaterial& surface,
                       const WorldVertex* const v[3], const glm::dvec3& b);

} // namespace shadelab::reference
