// SPDX-License-Identifier: MIT
// Term views (docs/lighting.md, "Term views"): every model's parts sum to its C exactly, and
// each part is the one the table names (LIGHTING.md's worked values, split).

#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "TestSupport.h"
#include "lighting/Evaluate.h"
#include "lighting/Terms.h"

namespace shadelab::lighting::test {
namespace {

constexpr Term parts[] = {Term::Ambient, Term::Diffuse, Term::Specular, Term::Emissive};

glm::dvec3 evaluateTerm(const Material& m, SurfacePoint point, std::span<const LightSample> lights,
                        const glm::dvec3& ia, Term term) {
    point.term = term;
    return evaluate(m, point, lights, ia);
}

glm::dvec3 unitOnSphere(std::mt19937& rng) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    glm::dvec3 v;
    do {
        v = {u(rng), u(rng), u(rng)};
    } while (glm::dot(v, v) < 1e-3 || glm::dot(v, v) > 1.0);
    return glm::normalize(v);
}

TEST(Terms, EveryModelsPartsSumToItsColour) {
    std::mt19937 rng(29);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (const ModelInfo& info : models()) {
        for (int trial = 0; trial < 400; ++trial) {
            Material m = materialFor(info.name);
            m.ra = glm::vec3(static_cast<float>(u(rng)));
            m.rd = glm::vec3(0.2f, 0.5f, 0.8f);
            m.rs = glm::vec3(static_cast<float>(u(rng)));
            m.h = static_cast<float>(1.0 + 60.0 * u(rng));
            m.roughness = static_cast<float>(0.05 + 0.9 * u(rng));
            m.smoothness = static_cast<float>(u(rng));
            m.metalness = static_cast<float>(u(rng));
            const glm::dvec3 N = unitOnSphere(rng);
            const SurfacePoint point = makeSurfacePoint(N, unitOnSphere(rng), unitOnSphere(rng));
            const std::vector<LightSample> lights = {{unitOnSphere(rng), {1.0, 0.9, 0.8}},
                                                     {unitOnSphere(rng), {0.3, 0.3, 0.5}}};
            const glm::dvec3 ia(0.2, 0.25, 0.3);
            const glm::dvec3 all = evaluateTerm(m, point, lights, ia, Term::All);
            glm::dvec3 sum(0.0);
            for (const Term t : parts) {
                sum += evaluateTerm(m, point, lights, ia, t);
            }
            for (int c = 0; c < 3; ++c) {
                ASSERT_NEAR(sum[c], all[c], 1e-12 * (1.0 + std::abs(all[c])))
                    << info.name << " trial " << trial;
            }
        }
    }
}

// LIGHTING.md's worked value "Phong, h = 1, N = L = V: the specular term is rs", split: ra Ia
// is ambient, rd (N.L) diffuse, rs specular; Blinn the same at N = H.
TEST(Terms, PhongAndBlinnSplitAsTheTableSays) {
    for (const char* name : {"phong", "blinn"}) {
        Material m = materialFor(name);
        m.ra = glm::vec3(0.125f);
        m.rd = glm::vec3(0.5f);
        m.rs = glm::vec3(0.25f);
        m.h = 1.0f;
        const SurfacePoint point = makeSurfacePoint(kN, kT, kN);
        const std::vector<LightSample> light = {{kN, glm::dvec3(1.0)}};
        const glm::dvec3 ia(1.0);
        EXPECT_DOUBLE_EQ(evaluateTerm(m, point, light, ia, Term::Ambient).r, 0.125) << name;
        EXPECT_DOUBLE_EQ(evaluateTerm(m, point, light, ia, Term::Diffuse).r, 0.5) << name;
        EXPECT_DOUBLE_EQ(evaluateTerm(m, point, light, ia, Term::Specular).r, 0.25) << name;
        EXPECT_DOUBLE_EQ(evaluateTerm(m, point, light, ia, Term::Emissive).r, 0.0) << name;
    }
}

// Strauss's worked value (s = m = t = 0): rd_s = 1, so the diffuse part is rd (N.L) and the
// ambient Ia rd; the specular part is j 0.1 ((R.V)+)^3, here with N = L = V: alpha = gamma = 0,
// F(0) = G(0) = 0, so j = 0 and rj = min(1, rn + (rn + kj) j) = 0: no highlight at all.
TEST(Terms, StraussSplitsItsWorkedValue) {
    Material m = materialFor("strauss");
    m.rd = glm::vec3(0.5f);
    m.smoothness = 0.0f;
    m.metalness = 0.0f;
    m.transparency = 0.0f;
    const SurfacePoint point = makeSurfacePoint(kN, kT, kN);
    const std::vector<LightSample> light = {{kN, glm::dvec3(1.0)}};
    const glm::dvec3 ia(0.5);
    EXPECT_DOUBLE_EQ(evaluateTerm(m, point, light, ia, Term::Ambient).r, 0.25);
    EXPECT_DOUBLE_EQ(evaluateTerm(m, point, light, ia, Term::Diffuse).r, 0.5);
    EXPECT_NEAR(evaluateTerm(m, point, light, ia, Term::Specular).r, 0.0, 1e-15);
}

// `constant` is unlit: its colour is light the surface gives off, the emissive part.
TEST(Terms, ConstantIsAllEmissive) {
    Material m = materialFor("constant");
    m.rd = glm::vec3(0.25f, 0.5f, 0.75f);
    const SurfacePoint point = makeSurfacePoint(kN, kT, kN);
    const std::vector<LightSample> light = {{kN, glm::dvec3(1.0)}};
    EXPECT_EQ(evaluateTerm(m, point, light, glm::dvec3(1.0), Term::Emissive),
              glm::dvec3(0.25, 0.5, 0.75));
    for (const Term t : {Term::Ambient, Term::Diffuse, Term::Specular}) {
        EXPECT_EQ(evaluateTerm(m, point, light, glm::dvec3(1.0), t), glm::dvec3(0.0));
    }
}

TEST(Terms, NamesRoundTripAndAllComposesNothing) {
    EXPECT_EQ(termNames(),
              (std::vector<std::string>{"all", "ambient", "diffuse", "specular", "emissive"}));
    for (const Term t : allTerms) {
        EXPECT_EQ(findTerm(termName(t)), t);
    }
    EXPECT_FALSE(findTerm("bogus"));
    EXPECT_EQ(termDefines(Term::All), "");
    EXPECT_EQ(termDefines(Term::Specular), "#define TERM_VIEW\n#define TERM_SPECULAR\n");
}

} // namespace
} // namespace shadelab::lighting::test
