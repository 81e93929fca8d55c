// SPDX-License-Identifier: MIT
#pragma once
// The reference's side of a material's maps (docs/lighting.md, "Maps"), the twin of
// shaders/maps.glsl and the emission lines of shaders/surface.frag: the material, normal and
// ambient occlusion at a pixel in Phong shading, and the emitted colour in every mode.

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "lighting/Material.h"
#include "reference/ReferenceShading.h"
#include "scene/Scene.h"

namespace shadelab::reference {

struct MappedPoint {
    lighting::Material material;
    glm::dvec3 N;
    double occlusion = 1.0; // multiplies the ambient light
};

// Whether the object's maps change its lighting here: Phong shading with a normal, specular,
// roughness or occlusion map (Gouraud and flat light with the geometric normal only).
bool hasLightingMaps(const scene::SurfaceMaterial& surface);

// The maps applied at uv of triangle v, whose interpolated normal is N and tangent T.
MappedPoint applyLightingMaps(const scene::SurfaceMaterial& surface, const WorldVertex* const v[3],
                              const glm::dvec2& uv, const glm::dvec3& N, const glm::dvec3& T);

// What the surface emits at uv (the emissive colour, times the emissive map's texel), added
// to the displayed colour after exposure and the tone curve.
glm::dvec3 emittedAt(const scene::SurfaceMaterial& surface, const glm::dvec2& uv);

} // namespace shadelab::reference
