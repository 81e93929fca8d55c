// SPDX-License-Identifier: MIT
#include "lighting/Models.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

// Every function here has a twin of the same name in shaders/models.glsl, written line for line
// alike, so that the float GPU result and this double reference agree to float precision.

namespace shadelab::lighting {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A dot product of float unit vectors resolves about 1e-7, so the GPU cannot tell a cosine
// below this from 0. Denominators that hold a cosine are floored here: at grazing angles the
// microfacet and Ward terms diverge, and a float product of two small cosines underflows to 0.
// Above the floor the formulas are exactly those of LIGHTING.md.
constexpr double kMinCosine = 1e-6;
// Cook-Torrance m and Ward's alphas are divisors (squared, or multiplied together); below this
// 1/m^2 and 1/(ax*ay) leave float's range. A highlight this narrow is below pixel size anyway.
constexpr double kMinRoughness = 1e-3;
// Squared length of L + V below which H is taken to be N (see halfVector).
constexpr double kMinHalfLength2 = 1e-24;

// Strauss' constants (LIGHTING.md).
constexpr double kStraussKf = 1.12;
constexpr double kStraussKg = 1.01;
constexpr double kStraussKj = 0.1;

glm::dvec3 d(const glm::vec3& v) {
    return glm::dvec3(v);
}
double positive(double x) {
    return std::max(x, 0.0);
}
// pow(0, 0) is 1 in C++ but undefined in GLSL; both sides use this guarded form, which
// gives 0 for a zero base (no highlight where the cosine is 0) whatever the exponent.
double guardedPow(double base, double exponent) {
    return base > 0.0 ? std::pow(base, exponent) : 0.0;
}
bool isLit(const Frame& f) {
    return glm::dot(f.N, f.L) > 0.0;
}
bool isSeen(const Frame& f) {
    return glm::dot(f.N, f.V) > 0.0;
}
// Rounding can put a dot product of unit vectors just outside [-1, 1]; pow and acos of such a
// value are NaN, and the negative half is excluded by the lit/seen guards anyway.
double clampCosine(double c) {
    return std::clamp(c, 0.0, 1.0);
}
double floorCosine(double c) {
    return std::max(c, kMinCosine);
}
// Multiplication rather than pow(), as in the GLSL twin, where pow() is undefined for a zero base.
double pow5(double x) {
    const double x2 = x * x;
    return x2 * x2 * x;
}
// Schlick's Fresnel, shared by Cook-Torrance and Ashikhmin-Shirley. The cosine is V.H, which
// equals L.H: using N.V here is the pitfall LIGHTING.md names.
glm::dvec3 schlick(const glm::dvec3& r0, double cosine) {
    return r0 + (1.0 - r0) * pow5(1.0 - cosine);
}

// normalize(L + V), or N where L + V all but vanishes, whose direction is then undefined and whose
// normalisation would be 0/0 (or NaN after underflow). Blinn, guarded by lit alone, meets it at
// V = -L. |L + V| >= N.L + N.V, so under the lit and seen guards it happens only where both
// cosines are below 1e-12, far inside the cosine floor.
glm::dvec3 halfVector(const Frame& f) {
    const glm::dvec3 v = f.L + f.V;
    const double length2 = glm::dot(v, v);
    return length2 > kMinHalfLength2 ? v * (1.0 / std::sqrt(length2)) : f.N;
}

// A term view (lighting/Terms.h) keeps only the parts it draws; the GLSL twins are the
// DIFFUSE_PART and SPECULAR_PART macros. The part is chosen, not multiplied by 0, so that a
// part left out cannot bring a NaN or an infinity into the one drawn.
glm::dvec3 diffusePart(const Frame& f, const glm::dvec3& c) {
    return drawsTerm(f.term, Term::Diffuse) ? c : glm::dvec3(0.0);
}
glm::dvec3 specularPart(const Frame& f, const glm::dvec3& c) {
    return drawsTerm(f.term, Term::Specular) ? c : glm::dvec3(0.0);
}

} // namespace

// F and G of Strauss. x is a normalised angle in [0, 1]; x - k never vanishes there because
// both constants exceed 1.
double straussFresnel(double x) {
    const double kf = kStraussKf;
    return (1.0 / ((x - kf) * (x - kf)) - 1.0 / (kf * kf)) /
           (1.0 / ((1.0 - kf) * (1.0 - kf)) - 1.0 / (kf * kf));
}
double straussShadow(double x) {
    const double kg = kStraussKg;
    return (1.0 / ((1.0 - kg) * (1.0 - kg)) - 1.0 / ((x - kg) * (x - kg))) /
           (1.0 / ((1.0 - kg) * (1.0 - kg)) - 1.0 / (kg * kg));
}
// acos(cosine) / (pi/2), clamped to [0, 1] as LIGHTING.md says; a negative cosine gives 1.
double straussAngle(double cosine) {
    return std::clamp(std::acos(clampCosine(cosine)) / (0.5 * kPi), 0.0, 1.0);
}

glm::dvec3 reflectConstant(const Material& m, const Frame&) {
    return d(m.rd);
}

glm::dvec3 reflectLambert(const Material& m, const Frame& f) {
    return diffusePart(f, d(m.rd) * positive(glm::dot(f.N, f.L)));
}

glm::dvec3 reflectPhong(const Material& m, const Frame& f) {
    const double nDotL = glm::dot(f.N, f.L);
    glm::dvec3 c = diffusePart(f, d(m.rd) * positive(nDotL));
    if (isLit(f)) {
        const glm::dvec3 r = 2.0 * nDotL * f.N - f.L;
        c += specularPart(f, d(m.rs) * guardedPow(std::min(positive(glm::dot(r, f.V)), 1.0), m.h));
    }
    return c;
}

glm::dvec3 reflectBlinn(const Material& m, const Frame& f) {
    glm::dvec3 c = diffusePart(f, d(m.rd) * positive(glm::dot(f.N, f.L)));
    if (isLit(f)) {
        const glm::dvec3 h = halfVector(f);
        c += specularPart(f, d(m.rs) * guardedPow(std::min(positive(glm::dot(f.N, h)), 1.0), m.h));
    }
    return c;
}

glm::dvec3 reflectCookTorrance(const Material& m, const Frame& f) {
    const double nDotL = glm::dot(f.N, f.L);
    glm::dvec3 c = diffusePart(f, d(m.rd) * positive(nDotL));
    if (!(isLit(f) && isSeen(f))) {
        return c;
    }
    const glm::dvec3 h = halfVector(f);
    const double nl = clampCosine(nDotL);
    const double nv = clampCosine(glm::dot(f.N, f.V));
    const double nh = floorCosine(clampCosine(glm::dot(f.N, h)));
    const double vh = floorCosine(clampCosine(glm::dot(f.V, h)));
    const double rough = std::max(static_cast<double>(m.roughness), kMinRoughness);
    const double m2 = rough * rough;
    const double nh2 = nh * nh;
    double D = 0.0;
    if (m.distribution == Distribution::Ggx) {
        // (N.H)^2 (a^2 - 1) + 1 regrouped as a sum of two non-negative terms: no cancellation
        // between the 1 and a large (N.H)^2 in float when a is small.
        const double k = (1.0 - nh2) + nh2 * m2;
        D = m2 / (kPi * k * k);
    } else {
        const double tan2 = (1.0 - nh2) / nh2;
        D = std::exp(-tan2 / m2) / (kPi * m2 * nh2 * nh2);
    }
    const double G = std::min({1.0, 2.0 * nh * nv / vh, 2.0 * nh * nl / vh});
    const glm::dvec3 F = schlick(d(m.f0), vh);
    // pi F D G / (4 N.V) is written as N.L * pi F D G / (4 N.L N.V) with both cosines floored:
    // equal above the floor, finite below it, and c / (N.L) stays symmetric in L and V there too.
    c += specularPart(f,
                      d(m.rs) * F * (kPi * D * G * nl / (4.0 * floorCosine(nl) * floorCosine(nv))));
    return c;
}

// Decision: the specular term has only the [lit] guard that LIGHTING.md writes, no [seen]. For
// an unseen V, gamma clamps to 1 and G(1) = 0, so j = 0 but rn may still give a highlight, as the
// formula says. Smoothness is clamped only from above (as ambientStrauss does); the colour C is rd.
glm::dvec3 reflectStrauss(const Material& m, const Frame& f) {
    const double s = std::min(static_cast<double>(m.smoothness), 0.999);
    const double metal = m.metalness;
    const double t = m.transparency;
    const double nDotL = glm::dot(f.N, f.L);
    const double rdS = (1.0 - s * s * s) * (1.0 - t);
    const double diffuseScale = 1.0 - metal * s;
    const double hs = 3.0 / (1.0 - s);
    const double rn = (1.0 - t) - rdS;
    const glm::dvec3 color = d(m.rd);
    glm::dvec3 c = diffusePart(f, color * (positive(nDotL) * diffuseScale * rdS));
    if (!isLit(f)) {
        return c;
    }
    // Angles, not cosines: feeding N.L to F and G is the pitfall LIGHTING.md names.
    const double alpha = straussAngle(nDotL);
    const double gamma = straussAngle(glm::dot(f.N, f.V));
    const double fAlpha = straussFresnel(alpha);
    const double j = fAlpha * straussShadow(alpha) * straussShadow(gamma);
    const double rj = std::min(1.0, rn + (rn + kStraussKj) * j);
    const glm::dvec3 specularColor = 1.0 + metal * (1.0 - fAlpha) * (color - 1.0);
    const glm::dvec3 r = 2.0 * nDotL * f.N - f.L;
    c += specularPart(f, specularColor * (guardedPow(clampCosine(glm::dot(r, f.V)), hs) * rj));
    return c;
}

glm::dvec3 reflectWard(const Material& m, const Frame& f) {
    const double nDotL = glm::dot(f.N, f.L);
    glm::dvec3 c = diffusePart(f, d(m.rd) * positive(nDotL));
    if (!(isLit(f) && isSeen(f))) {
        return c;
    }
    // H normalised: an unnormalised L + V inside the dot products is the pitfall LIGHTING.md names.
    const glm::dvec3 h = halfVector(f);
    const double nl = clampCosine(nDotL);
    const double nv = clampCosine(glm::dot(f.N, f.V));
    const double nh = floorCosine(clampCosine(glm::dot(f.N, h)));
    const double ax = std::max(static_cast<double>(m.alphaX), kMinRoughness);
    const double ay = std::max(static_cast<double>(m.alphaY), kMinRoughness);
    // The exponent as LIGHTING.md writes it, not as tan^2 from 1 - (N.H)^2, which cancels in
    // float near the highlight. A huge argument only sends exp() to 0.
    const double hx = glm::dot(h, f.T) / ax;
    const double hy = glm::dot(h, f.B) / ay;
    const double lobe = std::exp(-(hx * hx + hy * hy) / (nh * nh));
    // Floored cosines under the root: the product of two small float cosines would underflow.
    c += specularPart(
        f, d(m.rs) * (lobe * nl / (4.0 * ax * ay * std::sqrt(floorCosine(nl) * floorCosine(nv)))));
    return c;
}

// Decision: the diffuse term rho_d is under the same [lit and seen] guard as rho_s, as the table
// row writes it. nu and nv are clamped to >= 0 so the normalisation's square root stays real.
glm::dvec3 reflectAshikhminShirley(const Material& m, const Frame& f) {
    if (!(isLit(f) && isSeen(f))) {
        return glm::dvec3(0.0);
    }
    const glm::dvec3 h = halfVector(f);
    const double nl = clampCosine(glm::dot(f.N, f.L));
    const double nv = clampCosine(glm::dot(f.N, f.V));
    const double nh = clampCosine(glm::dot(f.N, h));
    const double vh = floorCosine(clampCosine(glm::dot(f.V, h)));
    const double expU = std::max(static_cast<double>(m.nu), 0.0);
    const double expV = std::max(static_cast<double>(m.nv), 0.0);
    const double ht = glm::dot(h, f.T);
    const double hb = glm::dot(h, f.B);
    // Decision: 1 - (N.H)^2 is computed as (H.T)^2 + (H.B)^2, its value in an orthonormal frame.
    // 1 - (N.H)^2 cancels in float near H = N and can reach 0 while the numerator does not,
    // giving an infinite exponent; this form keeps the exponent a weighted mean of nu and nv.
    // At H = N exactly the base is 1 and any exponent gives 1; the mean is used.
    const double sin2 = ht * ht + hb * hb;
    const double exponent =
        sin2 > 0.0 ? (expU * ht * ht + expV * hb * hb) / sin2 : 0.5 * (expU + expV);
    const glm::dvec3 rs = d(m.rs);
    const glm::dvec3 F = schlick(rs, vh);
    const double norm = std::sqrt((expU + 1.0) * (expV + 1.0)) / (8.0 * kPi);
    const glm::dvec3 rhoS =
        F * (norm * guardedPow(nh, exponent) / (vh * std::max(floorCosine(nl), floorCosine(nv))));
    const glm::dvec3 rhoD = (28.0 / (23.0 * kPi)) * d(m.rd) * (1.0 - rs) *
                            ((1.0 - pow5(1.0 - 0.5 * nl)) * (1.0 - pow5(1.0 - 0.5 * nv)));
    return kPi * nl * (diffusePart(f, rhoD) + specularPart(f, rhoS));
}

glm::dvec3 ambientStandard(const Material& m, const glm::dvec3& ia) {
    return ia * d(m.ra);
}
glm::dvec3 ambientNone(const Material&, const glm::dvec3&) {
    return glm::dvec3(0.0);
}
glm::dvec3 ambientStrauss(const Material& m, const glm::dvec3& ia) {
    const double s = std::min(static_cast<double>(m.smoothness), 0.999);
    return ia * d(m.rd) * (1.0 - s * s * s) * (1.0 - m.transparency);
}

} // namespace shadelab::lighting
