// SPDX-License-Identifier: MIT
#pragma once
// The local geometry one lighting evaluation needs, in double precision (LIGHTING.md, Notation).

#include <glm/vec3.hpp>

#include "lighting/Terms.h"

namespace shadelab::lighting {

// Unit vectors at the shaded point P, all in world space.
struct Frame {
    glm::dvec3 N; // surface normal
    glm::dvec3 T; // tangent, orthogonal to N
    glm::dvec3 B; // bitangent, cross(N, T)
    glm::dvec3 V; // towards the eye
    glm::dvec3 L; // towards the light
    // The part of C drawn (lighting/Terms.h): a model's c(L) returns only its parts of it.
    Term term = Term::All;
};

// A light as seen from P: direction, colour and attenuation already resolved.
struct LightSample {
    glm::dvec3 L;        // unit vector towards the light
    glm::dvec3 radiance; // att * Li
};

} // namespace shadelab::lighting
