// SPDX-License-Identifier: MIT
// Hand-computed values of the four physically based models in the canonical frame (N = +z,
// T = +x, B = +y). Each expectation is worked out from LIGHTING.md in the comment beside it and
// written as a literal (evaluated independently, to 15 digits), so a wrong term, a swapped
// argument or a missed factor of pi in Models.cpp fails.

#include <gtest/gtest.h>

#include "TestSupport.h"
#include "lighting/Models.h"

namespace shadelab::lighting {
namespace {

using namespace test;

// The literals carry 15 significant digits; the sums they enter are O(1).
constexpr double kTolerance = 1e-12;

void expectNear(const glm::dvec3& actual, const glm::dvec3& expected) {
    EXPECT_NEAR(actual.x, expected.x, kTolerance);
    EXPECT_NEAR(actual.y, expected.y, kTolerance);
    EXPECT_NEAR(actual.z, expected.z, kTolerance);
}

Material cookTorrance(Distribution distribution, float roughness, float f0) {
    Material m = materialFor("cook-torrance");
    m.distribution = distribution;
    m.roughness = roughness;
    m.f0 = glm::vec3(f0);
    m.rd = glm::vec3(0.25f, 0.5f, 0.75f);
    m.rs = glm::vec3(1.0f, 0.5f, 0.25f);
    return m;
}

// N = L = V: H = N, so N.H = V.H = 1, F = f0, G = min(1, 2, 2) = 1, and both distributions give
// D = 1 / (pi m^2) (Beckmann: exp(0) / (pi m^2 1); GGX: m^2 / (pi (m^2 - 1 + 1)^2)). The
// specular term is rs pi f0 / (pi m^2) / 4 = rs f0 / (4 m^2) = rs 0.04 / 0.36 at the defaults.
TEST(SpotValues, CookTorranceAtNormalIncidence) {
    for (Distribution dist : {Distribution::Beckmann, Distribution::Ggx}) {
        const Material m = cookTorrance(dist, 0.3f, 0.04f);
        const double m2 = double(0.3f) * double(0.3f);
        const double spec = double(0.04f) / (4.0 * m2); // 0.111...
        const glm::dvec3 expected = glm::dvec3(m.rd) + glm::dvec3(m.rs) * spec;
        expectNear(reflectCookTorrance(m, canonicalFrame(kN, kN)), expected);
    }
}

// V = N, L 60 degrees from N: H is 30 degrees from N, N.H = V.H = cos 30 = sqrt(3)/2,
// N.L = 1/2, N.V = 1. G = min(1, 2 N.H N.V / V.H = 2, 2 N.H N.L / V.H = 1) = 1.
// F = 0.04 + 0.96 (1 - sqrt(3)/2)^5 = 0.0400414365431394.
// Beckmann: tan^2 30 = 1/3, D = exp(-(1/3) / 0.09) / (pi 0.09 (3/4)^2) = 0.154877029345866.
// GGX: (3/4)(0.09 - 1) + 1 = 0.3175, D = 0.09 / (pi 0.3175^2) = 0.284187634760158.
// Specular = pi F D G / 4 = 0.00487064572270441 (Beckmann), 0.00893726651096173 (GGX).
// The material holds floats: with m = 0.3f and f0 = 0.04f exactly, the same formulas give the
// literals below, which differ from those in the 9th digit.
TEST(SpotValues, CookTorranceOffSpecular) {
    const Frame f = canonicalFrame(tiltedTowardsT(60.0), kN);
    const double beckmann = 0.00487064666051519;
    const double ggx = 0.00893726671967909;
    const Material mb = cookTorrance(Distribution::Beckmann, 0.3f, 0.04f);
    const Material mg = cookTorrance(Distribution::Ggx, 0.3f, 0.04f);
    const glm::dvec3 cb = reflectCookTorrance(mb, f);
    const glm::dvec3 cg = reflectCookTorrance(mg, f);
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(cb[i], mb.rd[i] * 0.5 + mb.rs[i] * beckmann, kTolerance);
        EXPECT_NEAR(cg[i], mg.rd[i] * 0.5 + mg.rs[i] * ggx, kTolerance);
    }
}

// V = N, L 80 degrees from N: H at 40 degrees, N.H = V.H = cos 40, N.L = cos 80. Now
// G = 2 N.H N.L / V.H = 2 cos 80 = 0.347296355333861 < 1: the masking term is active.
// With m = 0.5 and f0 = 0.5 (exactly representable):
// F = 0.5 + 0.5 (1 - cos 40)^5; D as above with N.H = cos 40.
// Specular = pi F D G / 4 = 0.0301878509577118 (Beckmann), 0.0346466810457900 (GGX).
TEST(SpotValues, CookTorranceGrazingLightIsMasked) {
    const Frame f = canonicalFrame(tiltedTowardsT(80.0), kN);
    const double nDotL = std::cos(radians(80.0));
    const Material mb = cookTorrance(Distribution::Beckmann, 0.5f, 0.5f);
    const Material mg = cookTorrance(Distribution::Ggx, 0.5f, 0.5f);
    const glm::dvec3 cb = reflectCookTorrance(mb, f);
    const glm::dvec3 cg = reflectCookTorrance(mg, f);
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(cb[i], mb.rd[i] * nDotL + mb.rs[i] * 0.0301878509577118, kTolerance);
        EXPECT_NEAR(cg[i], mg.rd[i] * nDotL + mg.rs[i] * 0.0346466810457900, kTolerance);
    }
}

Material strauss(float s, float metal, float t) {
    Material m = materialFor("strauss");
    m.smoothness = s;
    m.metalness = metal;
    m.transparency = t;
    m.rd = glm::vec3(0.75f, 0.5f, 0.25f);
    return m;
}

// N = L = V, s = 0.5, t = 0: alpha = gamma = 0, F(0) = 0 so j = 0, rd_s = 1 - 1/8 = 0.875,
// rn = 1 - 0.875 = 0.125 = rj, R.V = 1.
//   m = 0: d = 1, Cs = 1:                     c = 0.875 C + 0.125.
//   m = 1: d = 1 - 0.5 = 0.5, Cs = 1 + (C - 1) = C: c = 0.4375 C + 0.125 C = 0.5625 C.
TEST(SpotValues, StraussAtNormalIncidence) {
    const Frame f = canonicalFrame(kN, kN);
    const Material dielectric = strauss(0.5f, 0.0f, 0.0f);
    expectNear(reflectStrauss(dielectric, f), 0.875 * glm::dvec3(dielectric.rd) + 0.125);
    const Material metal = strauss(0.5f, 1.0f, 0.0f);
    expectNear(reflectStrauss(metal, f), 0.5625 * glm::dvec3(metal.rd));
}

// L 60 degrees from N towards T, V its mirror image (so R = V, R.V = 1); s = 0.5, m = 0.5,
// t = 0.25, C = (0.8, 0.4, 0.2). alpha = gamma = 60/90 = 2/3: normalised angles (feeding the
// cosine 0.5 instead gives a different j and fails this test).
//   F(2/3) = (1/(2/3 - 1.12)^2 - 1/1.12^2) / (1/0.12^2 - 1/1.12^2) = 0.0592700078133721
//   G(2/3) = (1/0.01^2 - 1/(2/3 - 1.01)^2) / (1/0.01^2 - 1/1.01^2) = 0.999249619727239
//   j = F G G = 0.0591810910973091
//   rd_s = 0.875 * 0.75 = 0.65625, rn = 0.75 - 0.65625 = 0.09375, d = 0.75
//   rj = 0.09375 + 0.19375 j = 0.105216336400104
//   Cs = 1 + 0.5 (1 - F) (C - 1); c = 0.5 d rd_s C + rj Cs
//      = (0.292193320068146, 0.173959787404231, 0.114843021072274)
//   and, with C held as the floats 0.8f, 0.4f, 0.2f, the literals below.
TEST(SpotValues, StraussMirrorDirectionUsesNormalisedAngles) {
    Material m = strauss(0.5f, 0.5f, 0.25f);
    m.rd = glm::vec3(0.8f, 0.4f, 0.2f);
    const glm::dvec3 c =
        reflectStrauss(m, canonicalFrame(tiltedTowardsT(60.0), tiltedTowardsT(-60.0)));
    EXPECT_NEAR(c.x, 0.292193323591780, kTolerance);
    EXPECT_NEAR(c.y, 0.173959789166048, kTolerance);
    EXPECT_NEAR(c.z, 0.114843021953182, kTolerance);
}

Material ward() {
    Material m = materialFor("ward");
    m.alphaX = 0.125f; // exactly representable, unlike the default 0.1
    m.alphaY = 0.5f;
    m.rd = glm::vec3(0.25f, 0.5f, 0.75f);
    m.rs = glm::vec3(1.0f, 0.5f, 0.25f);
    return m;
}

// N = L = V: H = N, H.T = H.B = 0, exp(0) = 1, sqrt(1 1) = 1:
// c = rd + rs / (4 ax ay) = rd + rs / (4 0.125 0.5) = rd + 4 rs.
TEST(SpotValues, WardAtNormalIncidence) {
    const Material m = ward();
    expectNear(reflectWard(m, canonicalFrame(kN, kN)), glm::dvec3(m.rd) + 4.0 * glm::dvec3(m.rs));
}

// V = N, L 10 degrees from N: H is 5 degrees from N, N.H = cos 5, N.L = cos 10, N.V = 1.
// Tilted towards T: exponent = (sin 5 / ax)^2 / cos^2 5 = (tan 5 / 0.125)^2 = 0.489873...;
// towards B: (tan 5 / 0.5)^2. c = cos 10 (rd + rs exp(-e) / (4 ax ay sqrt(cos 10))).
// A swap of alphaX and alphaY, or of T and B, exchanges the two and fails.
TEST(SpotValues, WardIsAnisotropic) {
    const Material m = ward();
    const double nDotL = std::cos(radians(10.0));
    const double t5 = std::tan(radians(5.0));
    const double lobeT = std::exp(-(t5 / 0.125) * (t5 / 0.125));
    const double lobeB = std::exp(-(t5 / 0.5) * (t5 / 0.5));
    EXPECT_NEAR(lobeT, 0.612704178343451, kTolerance); // hand values, holding the lines above
    EXPECT_NEAR(lobeB, 0.969846890312498, kTolerance);
    const double scale = nDotL / (4.0 * 0.125 * 0.5 * std::sqrt(nDotL));
    expectNear(reflectWard(m, canonicalFrame(tiltedTowardsT(10.0), kN)),
               glm::dvec3(m.rd) * nDotL + glm::dvec3(m.rs) * (lobeT * scale));
    expectNear(reflectWard(m, canonicalFrame(tiltedTowardsB(10.0), kN)),
               glm::dvec3(m.rd) * nDotL + glm::dvec3(m.rs) * (lobeB * scale));
}

Material ashikhminShirley(float rd, float rs) {
    Material m = materialFor("ashikhmin-shirley");
    m.rd = glm::vec3(rd);
    m.rs = glm::vec3(rs);
    m.nu = 10.0f;
    m.nv = 100.0f;
    return m;
}

// N = L = V: H = N, (N.H)^e = 1, H.V = 1, max(N.L, N.V) = 1, F = Rs + (1 - Rs) 0 = Rs.
// pi rho_s = sqrt(11 101) / 8 Rs; pi rho_d = 28/23 Rd (1 - Rs) (1 - (1/2)^5)^2.
// With Rd = Rs = 0.5: c = 2.06051882848 + 0.30833363721 = 2.3688524656928.
TEST(SpotValues, AshikhminShirleyAtNormalIncidence) {
    const Material m = ashikhminShirley(0.5f, 0.5f);
    expectNear(reflectAshikhminShirley(m, canonicalFrame(kN, kN)), glm::dvec3(2.36885246569280));
    // Rs = 1 (the default): no diffuse at all, F = 1.
    const Material mirror = ashikhminShirley(0.5f, 1.0f);
    expectNear(reflectAshikhminShirley(mirror, canonicalFrame(kN, kN)),
               glm::dvec3(std::sqrt(11.0 * 101.0) / 8.0));
}

// V = N, L 20 degrees from N: H at 10 degrees, N.H = H.V = cos 10, N.L = cos 20, N.V = 1, and
// max(N.L, N.V) = 1. Tilted towards T, H.B = 0 and the exponent is nu sin^2 / sin^2 = nu = 10;
// towards B it is nv = 100. F = 0.5 + 0.5 (1 - cos 10)^5.
// c = pi cos20 (rho_d + sqrt(11 101)/(8 pi) cos10^e F / cos10)
//   = 1.97108752974795 (towards T), 0.695501307556807 (towards B), with Rd = Rs = 0.5.
TEST(SpotValues, AshikhminShirleyIsAnisotropic) {
    const Material m = ashikhminShirley(0.5f, 0.5f);
    expectNear(reflectAshikhminShirley(m, canonicalFrame(tiltedTowardsT(20.0), kN)),
               glm::dvec3(1.97108752974795));
    expectNear(reflectAshikhminShirley(m, canonicalFrame(tiltedTowardsB(20.0), kN)),
               glm::dvec3(0.695501307556807));
}

} // namespace
} // namespace shadelab::lighting
