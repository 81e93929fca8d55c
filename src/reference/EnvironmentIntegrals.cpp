// SPDX-License-Identifier: MIT
#include "reference/EnvironmentIntegrals.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "lighting/Environment.h"
#include "reference/TextureSampling.h"

namespace shadelab::reference {

using glm::dvec3;

EnvironmentIntegrals::EnvironmentIntegrals(const scene::Sky& sky, double intensity,
                                           unsigned samples)
    : sky_(sky), intensity_(intensity), samples_(samples) {}

dvec3 EnvironmentIntegrals::irradiance(const dvec3& N) const {
    dvec3 t, b;
    lighting::orthonormalBasis(N, t, b);
    dvec3 sum(0.0);
    for (unsigned i = 0; i < samples_; ++i) {
        const dvec3 l = lighting::sampleCosine(lighting::hammersley(i, samples_));
        sum += skyColor(sky_, glm::normalize(l.x * t + l.y * b + l.z * N));
    }
    return sum / static_cast<double>(samples_);
}

dvec3 EnvironmentIntegrals::prefiltered(const dvec3& R, double roughness,
                                        lighting::Distribution distribution) const {
    dvec3 t, b;
    lighting::orthonormalBasis(R, t, b);
    dvec3 sum(0.0);
    double weight = 0.0;
    for (unsigned i = 0; i < samples_; ++i) {
        const dvec3 h =
            lighting::sampleHalfVector(distribution, roughness, lighting::hammersley(i, samples_));
        // V = N = +z: l = reflect(-V, h) = 2 (h.z) h - z.
        const dvec3 l = 2.0 * h.z * h - dvec3(0.0, 0.0, 1.0);
        if (l.z <= 0.0) {
            continue;
        }
        sum += l.z * skyColor(sky_, glm::normalize(l.x * t + l.y * b + l.z * R));
        weight += l.z;
    }
    return weight > 0.0 ? sum / weight : dvec3(0.0);
}

glm::dvec2 EnvironmentIntegrals::brdf(double nv, double roughness,
                                      lighting::Distribution distribution) const {
    return lighting::splitSumBrdf(nv, roughness, distribution, samples_);
}

dvec3 EnvironmentIntegrals::term(const lighting::Material& material,
                                 const lighting::SurfacePoint& point) const {
    const lighting::Frame frame{point.N, point.T, point.B, point.V, point.N};
    lighting::EnvironmentLobes lobes =
        lighting::environmentRule(material.model).lobes(material, frame);
    // A term view draws the sky's diffuse lobe as diffuse light and its specular lobe as
    // specular (docs/lighting.md, "Term views"); environment.glsl chooses the same.
    if (!lighting::drawsTerm(point.term, lighting::Term::Diffuse)) {
        lobes.diffuse = dvec3(0.0);
    }
    if (!lighting::drawsTerm(point.term, lighting::Term::Specular)) {
        lobes.specular = dvec3(0.0);
    }
    dvec3 color = lobes.diffuse * irradiance(point.N);
    if (lobes.specular != dvec3(0.0)) {
        const double nv = std::clamp(glm::dot(point.N, point.V), 0.0, 1.0);
        dvec3 specular = lobes.specular;
        if (lobes.splitSum) {
            const glm::dvec2 ab = brdf(nv, lobes.roughness, lobes.distribution);
            specular *= dvec3(material.f0) * ab.x + ab.y;
        }
        const dvec3 R = glm::normalize(2.0 * glm::dot(point.N, point.V) * point.N - point.V);
        color += specular * prefiltered(R, lobes.roughness, lobes.distribution);
    }
    return intensity_ * color;
}

dvec3 EnvironmentIntegrals::unsplitCookTorrance(const lighting::Material& material,
                                                const lighting::SurfacePoint& point) const {
    const double nv = std::max(glm::dot(point.N, point.V), 1e-4);
    dvec3 t, b;
    lighting::orthonormalBasis(point.N, t, b);
    const dvec3 f0(material.f0);
    dvec3 sum(0.0);
    for (unsigned i = 0; i < samples_; ++i) {
        const dvec3 hl = lighting::sampleHalfVector(material.distribution, material.roughness,
                                                    lighting::hammersley(i, samples_));
        const dvec3 H = glm::normalize(hl.x * t + hl.y * b + hl.z * point.N);
        const double vh = glm::dot(point.V, H);
        const dvec3 L = 2.0 * vh * H - point.V;
        const double nl = glm::dot(point.N, L), nh = hl.z;
        if (nl <= 0.0 || vh <= 0.0) {
            continue;
        }
        const double G = std::min({1.0, 2.0 * nh * nv / vh, 2.0 * nh * nl / vh});
        const double fc = std::pow(1.0 - vh, 5.0);
        sum += (f0 + (1.0 - f0) * fc) * (G * vh / (nh * nv)) * skyColor(sky_, glm::normalize(L));
    }
    return intensity_ * dvec3(material.rs) * sum / static_cast<double>(samples_);
}

} // namespace shadelab::reference
