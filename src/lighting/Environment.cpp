// SPDX-License-Identifier: MIT
#include "lighting/Environment.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "lighting/Models.h"
#include "lighting/Registry.h"

// Every lobe function here has a twin of the same name in shaders/environment.glsl.

namespace shadelab::lighting {
namespace {

constexpr double kPi = 3.14159265358979323846;

glm::dvec3 d(const glm::vec3& v) {
    return glm::dvec3(v);
}
double clamp01(double x) {
    return std::clamp(x, 0.0, 1.0);
}
double pow5(double x) {
    const double x2 = x * x;
    return x2 * x2 * x;
}
// The specular lobes reflect the sky towards the eye only from the side the eye sees.
bool seen(const Frame& f) {
    return glm::dot(f.N, f.V) > 0.0;
}
EnvironmentLobes diffuseAndBeckmann(const glm::dvec3& diffuse, const glm::dvec3& specular,
                                    double roughness, const Frame& f) {
    EnvironmentLobes lobes;
    lobes.diffuse = diffuse;
    lobes.specular = seen(f) ? specular : glm::dvec3(0.0);
    lobes.roughness = clamp01(roughness);
    return lobes;
}

} // namespace

EnvironmentLobes environmentNone(const Material&, const Frame&) {
    EnvironmentLobes lobes;
    return lobes;
}

EnvironmentLobes environmentLambert(const Material& m, const Frame& f) {
    return diffuseAndBeckmann(d(m.rd), glm::dvec3(0.0), 1.0, f);
}

EnvironmentLobes environmentPhong(const Material& m, const Frame& f) {
    return diffuseAndBeckmann(d(m.rd), d(m.rs) * phongSkyAlbedo(m.h), phongEquivalentRoughness(m.h),
                              f);
}

EnvironmentLobes environmentBlinn(const Material& m, const Frame& f) {
    return diffuseAndBeckmann(d(m.rd), d(m.rs) * blinnSkyAlbedo(m.h), blinnEquivalentRoughness(m.h),
                              f);
}

EnvironmentLobes environmentCookTorrance(const Material& m, const Frame& f) {
    EnvironmentLobes lobes = diffuseAndBeckmann(d(m.rd), d(m.rs), m.roughness, f);
    lobes.distribution = m.distribution;
    lobes.splitSum = true;
    return lobes;
}

// The diffuse weight is the diffuse term's own, d rd_s C; the specular one is the specular
// term's at the mirror direction (alpha = gamma, (R.V) = 1): rj Cs, on the Phong-like lobe of
// exponent hs.
EnvironmentLobes environmentStrauss(const Material& m, const Frame& f) {
    const double s = std::min(static_cast<double>(m.smoothness), 0.999);
    const double metal = m.metalness;
    const double t = m.transparency;
    const double rdS = (1.0 - s * s * s) * (1.0 - t);
    const double rn = (1.0 - t) - rdS;
    const double gamma = straussAngle(glm::dot(f.N, f.V));
    const double fGamma = straussFresnel(gamma);
    const double g = straussShadow(gamma);
    const double rj = std::min(1.0, rn + (rn + 0.1) * fGamma * g * g);
    const glm::dvec3 specularColor = 1.0 + metal * (1.0 - fGamma) * (d(m.rd) - 1.0);
    return diffuseAndBeckmann(d(m.rd) * ((1.0 - metal * s) * rdS), specularColor * rj,
                              phongEquivalentRoughness(3.0 / (1.0 - s)), f);
}

// Isotropic: the lobe of the mean roughness sqrt(alphaX alphaY), whose albedo is about rs.
EnvironmentLobes environmentWard(const Material& m, const Frame& f) {
    const double alpha = std::sqrt(std::max(static_cast<double>(m.alphaX), 0.0) *
                                   std::max(static_cast<double>(m.alphaY), 0.0));
    return diffuseAndBeckmann(d(m.rd), d(m.rs), alpha, f);
}

// rho_d integrates to Rd (1 - Rs)(1 - (1 - N.V/2)^5) over a uniform sky (the 28/23 is that
// normalisation), which stands for its weight on E(N). The specular lobe is a Blinn lobe of
// the mean exponent sqrt(nu nv), times Schlick's F at N.V.
EnvironmentLobes environmentAshikhminShirley(const Material& m, const Frame& f) {
    const double nv = clamp01(glm::dot(f.N, f.V));
    const glm::dvec3 rs = d(m.rs);
    const glm::dvec3 diffuse = d(m.rd) * (1.0 - rs) * (1.0 - pow5(1.0 - 0.5 * nv));
    const glm::dvec3 fresnel = rs + (1.0 - rs) * pow5(1.0 - nv);
    const double n = std::sqrt(std::max(static_cast<double>(m.nu), 0.0) *
                               std::max(static_cast<double>(m.nv), 0.0));
    return diffuseAndBeckmann(diffuse, fresnel, blinnEquivalentRoughness(n), f);
}

const EnvironmentRule& environmentRule(ModelId model) {
    static const EnvironmentRule rules[] = {
        {"constant", environmentNone, "environmentNone", false},
        {"lambert", environmentLambert, "environmentLambert", false},
        {"phong", environmentPhong, "environmentPhong"},
        {"blinn", environmentBlinn, "environmentBlinn"},
        {"cook-torrance", environmentCookTorrance, "environmentCookTorrance"},
        {"strauss", environmentStrauss, "environmentStrauss"},
        {"ward", environmentWard, "environmentWard"},
        {"ashikhmin-shirley", environmentAshikhminShirley, "environmentAshikhminShirley"},
    };
    const std::string_view name = lighting::model(model).name;
    for (const EnvironmentRule& rule : rules) {
        if (rule.model == name) {
            return rule;
        }
    }
    return rules[0]; // a model without a rule reflects no sky
}

double blinnEquivalentRoughness(double h) {
    return std::sqrt(2.0 / (std::max(h, 0.0) + 2.0));
}

double phongEquivalentRoughness(double h) {
    return blinnEquivalentRoughness(4.0 * std::max(h, 0.0));
}

double phongSkyAlbedo(double h) {
    return 2.0 / (std::max(h, 0.0) + 1.0);
}

double blinnSkyAlbedo(double h) {
    const double n = std::max(h, 0.0) + 2.0;
    return 8.0 * (1.0 - std::pow(2.0, -0.5 * n)) / n;
}

glm::dvec2 hammersley(unsigned i, unsigned n) {
    unsigned bits = i;
    bits = (bits << 16u) | (bits >> 16u);
    bits = ((bits & 0x55555555u) << 1u) | ((bits & 0xAAAAAAAAu) >> 1u);
    bits = ((bits & 0x33333333u) << 2u) | ((bits & 0xCCCCCCCCu) >> 2u);
    bits = ((bits & 0x0F0F0F0Fu) << 4u) | ((bits & 0xF0F0F0F0u) >> 4u);
    bits = ((bits & 0x00FF00FFu) << 8u) | ((bits & 0xFF00FF00u) >> 8u);
    return {(static_cast<double>(i) + 0.5) / n, static_cast<double>(bits) * 2.3283064365386963e-10};
}

glm::dvec3 sampleHalfVector(Distribution distribution, double roughness, const glm::dvec2& xi) {
    const double m = std::max(roughness, minimumEnvironmentRoughness);
    // Inverting the cumulative distribution of D(h) (N.h) in cos(theta):
    //   Beckmann: tan^2 = -m^2 ln(1 - u);  GGX: cos^2 = (1 - u) / (1 + (m^2 - 1) u).
    double cos2 = 0.0;
    if (distribution == Distribution::Ggx) {
        cos2 = (1.0 - xi.x) / (1.0 + (m * m - 1.0) * xi.x);
    } else {
        cos2 = 1.0 / (1.0 - m * m * std::log(1.0 - xi.x));
    }
    const double cosTheta = std::sqrt(cos2);
    const double sinTheta = std::sqrt(std::max(1.0 - cos2, 0.0));
    const double phi = 2.0 * kPi * xi.y;
    return {sinTheta * std::cos(phi), sinTheta * std::sin(phi), cosTheta};
}

glm::dvec3 sampleCosine(const glm::dvec2& xi) {
    const double r = std::sqrt(xi.x);
    const double phi = 2.0 * kPi * xi.y;
    return {r * std::cos(phi), r * std::sin(phi), std::sqrt(std::max(1.0 - xi.x, 0.0))};
}

void orthonormalBasis(const glm::dvec3& n, glm::dvec3& t, glm::dvec3& b) {
    const glm::dvec3 up = std::abs(n.z) < 0.999 ? glm::dvec3(0, 0, 1) : glm::dvec3(1, 0, 0);
    t = glm::normalize(glm::cross(up, n));
    b = glm::cross(n, t);
}

glm::dvec2 splitSumBrdf(double nv, double roughness, Distribution distribution, unsigned samples) {
    nv = std::max(nv, 1e-4);
    const glm::dvec3 V(std::sqrt(1.0 - nv * nv), 0.0, nv);
    glm::dvec2 sum(0.0);
    for (unsigned i = 0; i < samples; ++i) {
        const glm::dvec3 H = sampleHalfVector(distribution, roughness, hammersley(i, samples));
        const double vh = glm::dot(V, H);
        const glm::dvec3 L = 2.0 * vh * H - V;
        const double nl = L.z, nh = H.z;
        if (nl <= 0.0 || vh <= 0.0) {
            continue;
        }
        // D cancels against the sample's density D (N.h) / (4 V.h): FDG/(4 N.V) / pdf.
        const double G = std::min({1.0, 2.0 * nh * nv / vh, 2.0 * nh * nl / vh});
        const double weight = G * vh / (nh * nv);
        const double fc = pow5(1.0 - vh);
        sum += glm::dvec2((1.0 - fc) * weight, fc * weight);
    }
    return sum / static_cast<double>(samples);
}

} // namespace shadelab::lighting
