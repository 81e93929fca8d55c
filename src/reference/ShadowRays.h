// SPDX-License-Identifier: MIT
#pragma once
// The exact shadow rule of SCENE_FORMAT.md ("Shadows"): a point receives a shadow-casting
// light only where the segment from it to the light (for a directional light, the ray towards
// -direction) meets no triangle of an object that casts shadows. Rays through a BVH; a
// caster whose alphaMode is mask blocks only where it is not cut out at the hit (its triangles
// are few, cards, and tested one by one).

#include <cstdint>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "reference/TriangleBvh.h"
#include "scene/Scene.h"

namespace shadelab::reference {

class ShadowRays {
public:
    // The triangles of every object that casts shadows, placed by this frame's matrices.
    ShadowRays(const scene::Scene& scene, const std::vector<glm::mat4>& models);

    // Whether the segment from P to a light at `position` (or, directional, the ray from P
    // along `towardsLight`) is blocked.
    bool blockedTowards(const glm::dvec3& P, const glm::dvec3& position) const;
    bool blockedAlong(const glm::dvec3& P, const glm::dvec3& towardsLight) const;

    std::size_t triangleCount() const { return bvh_.triangleCount(); }

private:
    struct MaskedTriangle {
        WorldTriangle world;
        glm::dvec2 uv[3];
        const scene::SurfaceMaterial* surface;
    };
    bool maskedHit(const glm::dvec3& P, const glm::dvec3& direction, double tMin,
                   double tMax) const;

    std::vector<MaskedTriangle> masked_;
    TriangleBvh bvh_;
};

} // namespace shadelab::reference
