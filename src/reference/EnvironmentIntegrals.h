// SPDX-License-Identifier: MIT
#pragma once
// The environment light of the CPU reference (docs/lighting.md, "Environment light"): the
// integrals of lighting/Environment.h computed by brute force, each pixel's own, with many
// sample directions against the sky function itself (TextureSampling's skyColor), never
// against the renderer's prefiltered maps.

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "lighting/Evaluate.h"
#include "lighting/Material.h"
#include "scene/Scene.h"

namespace shadelab::reference {

class EnvironmentIntegrals {
public:
    // `samples` Hammersley points per integral; the sky is read as the sky pass draws it.
    EnvironmentIntegrals(const scene::Sky& sky, double intensity, unsigned samples = 2048);

    // E(N) = (1/pi) * integral of L(l) (N.l)+ dl: cosine-weighted samples.
    glm::dvec3 irradiance(const glm::dvec3& N) const;
    // S(R, m, D): samples of D around N = V = R, each reflected sky weighted by N.l.
    glm::dvec3 prefiltered(const glm::dvec3& R, double roughness,
                           lighting::Distribution distribution) const;
    // The split sum's A and B at this N.V, integrated for this pixel.
    glm::dvec2 brdf(double nv, double roughness, lighting::Distribution distribution) const;

    // intensity * (diffuse (.) E(N) + specular (.) S(R)) for the material's model.
    glm::dvec3 term(const lighting::Material& material, const lighting::SurfacePoint& point) const;

    // Cook-Torrance's specular term without the split: the integral of the sky times
    // rs F D G / (4 N.V) at the point's own N and V, to measure what the split sum leaves out.
    glm::dvec3 unsplitCookTorrance(const lighting::Material& material,
                                   const lighting::SurfacePoint& point) const;

private:
    const scene::Sky& sky_;
    double intensity_;
    unsigned samples_;
};

} // namespace shadelab::reference
