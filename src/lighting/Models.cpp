#include "lighting/Models.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace shadelab::lighting {
namespace {

glm::dvec3 d(const glm::vec3& v) { return glm::dvec3(v); }
double positive(double x) { return std::max(x, 0.0); }
// pow(0, 0) is 1 in C++ but undefined in GLSL; both sides use this guarded form, which
// gives 0 for a zero base (no highlight where the cosine is 0) whatever the exponent.
double guardedPow(double base, double exponent) {
    return base > 0.0 ? std::pow(base, exponent) : 0.0;
}
bool isLit(const Frame& f) { return glm::dot(f.N, f.L) > 0.0; }

} // namespace

glm::dvec3 reflectConstant(const Material& m, const Frame&) { return d(m.rd); }

glm::dvec3 reflectLambert(const Material& m, const Frame& f) {
    return d(m.rd) * positive(glm::dot(f.N, f.L));
}

glm::dvec3 reflectPhong(const Material& m, const Frame& f) {
    const double nDotL = glm::dot(f.N, f.L);
    glm::dvec3 c = d(m.rd) * positive(nDotL);
    if (isLit(f)) {
        const glm::dvec3 r = 2.0 * nDotL * f.N - f.L;
        c += d(m.rs) * guardedPow(std::min(positive(glm::dot(r, f.V)), 1.0), m.h);
    }
    return c;
}

glm::dvec3 reflectBlinn(const Material& m, const Frame& f) {
    glm::dvec3 c = d(m.rd) * positive(glm::dot(f.N, f.L));
    if (isLit(f)) {
        const glm::dvec3 h = glm::normalize(f.L + f.V);
        c += d(m.rs) * guardedPow(std::min(positive(glm::dot(f.N, h)), 1.0), m.h);
    }
    return c;
}

// The four models below are placeholders until their LIGHTING.md formulas land.
glm::dvec3 reflectCookTorrance(const Material& m, const Frame& f) { return reflectLambert(m, f); }
glm::dvec3 reflectStrauss(const Material& m, const Frame& f) { return reflectLambert(m, f); }
glm::dvec3 reflectWard(const Material& m, const Frame& f) { return reflectLambert(m, f); }
glm::dvec3 reflectAshikhminShirley(const Material& m, const Frame& f) {
    return reflectLambert(m, f);
}

glm::dvec3 ambientStandard(const Material& m, const glm::dvec3& ia) { return ia * d(m.ra); }
glm::dvec3 ambientNone(const Material&, const glm::dvec3&) { return glm::dvec3(0.0); }
glm::dvec3 ambientStrauss(const Material& m, const glm::dvec3& ia) {
    const double s = std::min(static_cast<double>(m.smoothness), 0.999);
    return ia * d(m.rd) * (1.0 - s * s * s) * (1.0 - m.transparency);
}

} // namespace shadelab::lighting
