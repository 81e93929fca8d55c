// SPDX-License-Identifier: MIT
// The "Worked values" table of LIGHTING.md, one test per row.
//
// The table states no tolerance. These are double-precision evaluations of short formulas, so
// they are held to kTolerance, a few thousand ulps of 1: tight enough that any wrong term fails.

#include <array>
#include <vector>

#include <gtest/gtest.h>

#include "TestSupport.h"
#include "lighting/Evaluate.h"
#include "lighting/Models.h"

namespace shadelab::lighting {
namespace {

using namespace test;

constexpr double kTolerance = 1e-12;

void expectNear(const glm::dvec3& actual, const glm::dvec3& expected, double tolerance) {
    EXPECT_NEAR(actual.x, expected.x, tolerance);
    EXPECT_NEAR(actual.y, expected.y, tolerance);
    EXPECT_NEAR(actual.z, expected.z, tolerance);
}

// Row 1: Lambert, rd = 1, light straight above the point, att = 1, ra = 0: C = 1.
TEST(WorkedValues, LambertWhiteUnderOverheadLightIsOne) {
    Material m = materialFor("lambert");
    m.rd = glm::vec3(1.0f);
    m.ra = glm::vec3(0.0f);
    const SurfacePoint point{kN, kT, kB, tiltedTowardsT(35.0)}; // V does not matter to Lambert
    const std::array lights{LightSample{kN, glm::dvec3(1.0)}};
    const glm::dvec3 c = evaluate(m, point, lights, glm::dvec3(1.0));
    expectNear(c, glm::dvec3(1.0), kTolerance);
    expectNear(toDisplay(c, false), glm::dvec3(1.0), kTolerance);
}

// Row 2: Phong, h = 1, N = L = V: the specular term is rs. With N.L = 1 the diffuse term is rd.
TEST(WorkedValues, PhongSpecularAtNormalIncidenceIsRs) {
    Material m = materialFor("phong");
    m.h = 1.0f;
    m.rd = glm::vec3(0.25f, 0.5f, 0.75f);
    m.rs = glm::vec3(0.3f, 0.6f, 0.9f);
    const glm::dvec3 c = reflectPhong(m, canonicalFrame(kN, kN));
    expectNear(c - glm::dvec3(m.rd), glm::dvec3(m.rs), kTolerance);
}

// The pitfall pow(0, 0) when h = 0: pow() of a zero base is undefined in GLSL, so both sides
// define ((x)+)^h as 0 for x <= 0 whatever h, and as 1 for x > 0 when h = 0 (a constant lobe
// over the lit side). Phong's R.V and Blinn's N.H are each put on either side of 0 here.
TEST(WorkedValues, ZeroShininessHasNoPowZeroZero) {
    for (std::string_view name : {"phong", "blinn"}) {
        Material m = materialFor(name);
        m.h = 0.0f;
        m.rd = glm::vec3(0.0f);
        m.rs = glm::vec3(0.5f);
        const ModelInfo& info = model(m.model);
        SCOPED_TRACE(name);
        // V at the mirror direction of L: R.V = 1 and N.H = 1.
        expectNear(info.reflect(m, canonicalFrame(tiltedTowardsT(30.0), tiltedTowardsT(-30.0))),
                   glm::dvec3(0.5), kTolerance);
        // V = -L: R.V = -cos(60) < 0 for Phong; for Blinn H falls back to N, N.H = 1.
        const glm::dvec3 expected = name == "phong" ? glm::dvec3(0.0) : glm::dvec3(0.5);
        expectNear(info.reflect(m, canonicalFrame(tiltedTowardsT(30.0), -tiltedTowardsT(30.0))),
                   expected, kTolerance);
    }
    // Phong with R.V exactly 0: L in the N-T plane, V along B, which is orthogonal to R.
    Material m = materialFor("phong");
    m.h = 0.0f;
    m.rd = glm::vec3(0.0f);
    expectNear(reflectPhong(m, canonicalFrame(tiltedTowardsT(45.0), kB)), glm::dvec3(0.0),
               kTolerance);
}

// Row 3: light behind the surface (N.L < 0), any h: only A remains, for every model that has
// lights. `constant` has no lights and no A: it stays rd.
TEST(WorkedValues, LightBehindLeavesOnlyAmbient) {
    const glm::dvec3 ia(0.7, 0.8, 0.9);
    const std::array behind{tiltedTowardsT(90.5), tiltedTowardsB(-120.0), -kN,
                            glm::normalize(glm::dvec3(0.3, -0.4, -1e-9))};
    const std::array views{kN,  tiltedTowardsT(-89.9), tiltedTowardsB(60.0),
                           -kN, tiltedTowardsT(-90.5), glm::normalize(glm::dvec3(-0.3, 0.4, 1e-9))};
    const std::array hs{0.0f, 1.0f, 32.0f, 1000.0f};
    for (const ModelInfo& info : models()) {
        for (float h : hs) {
            Material m = materialFor(info.name);
            m.h = h;
            m.smoothness = h / 1000.0f; // vary Strauss too
            for (const glm::dvec3& L : behind) {
                for (const glm::dvec3& V : views) {
                    SCOPED_TRACE(testing::Message() << info.name << " h=" << h);
                    const SurfacePoint point{kN, kT, kB, V};
                    const std::array lights{LightSample{L, glm::dvec3(1.0, 0.5, 2.0)}};
                    const glm::dvec3 c = evaluate(m, point, lights, ia);
                    if (info.usesLights) {
                        EXPECT_EQ(c, info.ambient(m, ia));
                        EXPECT_EQ(info.reflect(m, canonicalFrame(L, V)), glm::dvec3(0.0));
                    } else {
                        EXPECT_EQ(c, glm::dvec3(m.rd));
                    }
                }
            }
        }
    }
}

// Row 4: Strauss, s = 0, m = 0, t = 0: rd_s = 1, hs = 3, rn = 0, so rj = min(1, 0.1 j) = 0.1 j,
// Cs = 1, d = 1, and c = rd (N.L) + j 0.1 ((R.V)+)^3, with j = F(alpha) G(alpha) G(gamma).
double straussF(double x) {
    const double kf = 1.12;
    return (1.0 / ((x - kf) * (x - kf)) - 1.0 / (kf * kf)) /
           (1.0 / ((1.0 - kf) * (1.0 - kf)) - 1.0 / (kf * kf));
}
double straussG(double x) {
    const double kg = 1.01;
    return (1.0 / ((1.0 - kg) * (1.0 - kg)) - 1.0 / ((x - kg) * (x - kg))) /
           (1.0 / ((1.0 - kg) * (1.0 - kg)) - 1.0 / (kg * kg));
}

TEST(WorkedValues, StraussZeroSmoothnessIsDiffusePlusCubicLobe) {
    Material m = materialFor("strauss");
    m.smoothness = 0.0f;
    m.metalness = 0.0f;
    m.transparency = 0.0f;
    m.rd = glm::vec3(0.2f, 0.5f, 0.9f);
    struct Case {
        double lightDegrees; // from N, towards T
        double viewDegrees;  // from N, towards T (negative: the mirror side)
    };
    const std::array cases{Case{60.0, -60.0}, Case{60.0, -40.0}, Case{30.0, 0.0},
                           Case{10.0, -85.0}, Case{75.0, -75.0}, Case{0.0, 0.0}};
    for (const Case& k : cases) {
        SCOPED_TRACE(testing::Message() << "L at " << k.lightDegrees << ", V at " << k.viewDegrees);
        const glm::dvec3 L = tiltedTowardsT(k.lightDegrees);
        const glm::dvec3 V = tiltedTowardsT(k.viewDegrees);
        // R is L mirrored in N: at -lightDegrees, so R.V = cos(difference of the two angles).
        const double rDotV = std::cos(radians(-k.lightDegrees - k.viewDegrees));
        const double alpha = k.lightDegrees / 90.0; // normalised angles
        const double gamma = std::abs(k.viewDegrees) / 90.0;
        const double j = straussF(alpha) * straussG(alpha) * straussG(gamma);
        const double nDotL = std::cos(radians(k.lightDegrees));
        const glm::dvec3 expected = glm::dvec3(m.rd) * nDotL + j * 0.1 * std::pow(rDotV, 3.0);
        expectNear(reflectStrauss(m, canonicalFrame(L, V)), expected, kTolerance);
    }
    // rd_s = 1 also shows in the ambient term: A = Ia rd.
    expectNear(ambientStrauss(m, glm::dvec3(0.5)), 0.5 * glm::dvec3(m.rd), kTolerance);
}

// The F and G of the previous test are the doc's; check their end points so that a typo in
// them cannot make the test agree with a wrong implementation.
TEST(WorkedValues, StraussHelperEndPoints) {
    EXPECT_NEAR(straussF(0.0), 0.0, kTolerance);
    EXPECT_NEAR(straussF(1.0), 1.0, kTolerance);
    EXPECT_NEAR(straussG(0.0), 1.0, kTolerance);
    EXPECT_NEAR(straussG(1.0), 0.0, kTolerance);
}

} // namespace
} // namespace shadelab::lighting
