// SPDX-License-Identifier: MIT
// The environment light's rules and integrals (lighting/Environment.h; docs/lighting.md,
// "Environment light"): every model has a rule and a GLSL twin, the equivalent roughnesses,
// the split sum's table at its known limits, and the samplers' densities.

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "lighting/Environment.h"
#include "lighting/Registry.h"

namespace shadelab::lighting {
namespace {

Frame facing() {
    return {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, 1}};
}

TEST(Environment, EveryModelHasARuleWithAGlslTwin) {
    std::ifstream in(std::string(SHADELAB_SHADER_DIR) + "/environment.glsl");
    std::ostringstream text;
    text << in.rdbuf();
    for (const ModelInfo& info : models()) {
        const EnvironmentRule& rule = environmentRule(*findModel(info.name));
        EXPECT_EQ(rule.model, info.name);
        EXPECT_NE(text.str().find("EnvironmentLobes " + std::string(rule.glslFunction) + "("),
                  std::string::npos)
            << rule.glslFunction;
    }
}

TEST(Environment, LambertTakesRdOnTheIrradianceAndNoSpecular) {
    Material m;
    m.model = *findModel("lambert");
    m.rd = glm::vec3(0.25f, 0.5f, 0.75f);
    const EnvironmentLobes lobes = environmentRule(m.model).lobes(m, facing());
    EXPECT_EQ(lobes.diffuse, glm::dvec3(m.rd));
    EXPECT_EQ(lobes.specular, glm::dvec3(0.0));
}

TEST(Environment, ConstantReflectsNoSky) {
    Material m;
    m.model = *findModel("constant");
    const EnvironmentLobes lobes = environmentRule(m.model).lobes(m, facing());
    EXPECT_EQ(lobes.diffuse, glm::dvec3(0.0));
    EXPECT_EQ(lobes.specular, glm::dvec3(0.0));
}

// m = sqrt(2 / (h + 2)) for Blinn, and Phong's lobe as narrow as Blinn's of 4h.
TEST(Environment, EquivalentRoughnessOfPhongAndBlinn) {
    EXPECT_NEAR(blinnEquivalentRoughness(32.0), std::sqrt(2.0 / 34.0), 1e-12);
    EXPECT_NEAR(phongEquivalentRoughness(32.0), std::sqrt(2.0 / 130.0), 1e-12);
    EXPECT_NEAR(blinnEquivalentRoughness(0.0), 1.0, 1e-12);
    // Near the peak the Blinn lobe and the Beckmann lobe of that m agree to second order.
    const double h = 200.0, m = blinnEquivalentRoughness(h), theta = 0.02;
    const double blinn = std::pow(std::cos(theta), h);
    const double beckmann = std::exp(-std::tan(theta) * std::tan(theta) / (m * m));
    EXPECT_NEAR(blinn, beckmann, 2e-3);
}

// (1/pi) times the lobe integrated over the lit hemisphere, the eye along N, by the midpoint
// rule in theta (the lobes do not depend on phi there): the integral the sky albedos claim.
double lobeIntegral(double h, bool blinn) {
    constexpr int steps = 200000;
    constexpr double pi = 3.14159265358979323846;
    double sum = 0.0;
    for (int i = 0; i < steps; ++i) {
        const double theta = (i + 0.5) * (pi / 2.0) / steps; // l's angle to N (= R = V)
        const double lobe =
            blinn ? std::pow(std::cos(theta / 2.0), h) : std::pow(std::cos(theta), h);
        sum += lobe * std::sin(theta);
    }
    return 2.0 * pi * sum * (pi / 2.0) / steps / pi;
}

TEST(Environment, PhongsAndBlinnsSkyAlbedoIsTheirLobesIntegral) {
    for (const double h : {0.0, 1.0, 8.0, 32.0, 200.0}) {
        EXPECT_NEAR(phongSkyAlbedo(h), lobeIntegral(h, false), 1e-6) << "phong, h = " << h;
        EXPECT_NEAR(blinnSkyAlbedo(h), lobeIntegral(h, true), 1e-6) << "blinn, h = " << h;
    }
    // h = 0: a lobe of 1 everywhere reflects the hemisphere's 2 pi / pi = 2.
    EXPECT_NEAR(phongSkyAlbedo(0.0), 2.0, 1e-12);
    EXPECT_NEAR(blinnSkyAlbedo(0.0), 2.0, 1e-12);
}

TEST(Environment, ADefaultPhongOrBlinnMaterialNoLongerMirrorsAllOfTheSky) {
    // rs = 1 used to weigh the prefiltered sky by 1, so under a bright sky every default
    // material went white; the weight is now the lobe's share of a white sky.
    for (const char* name : {"phong", "blinn"}) {
        Material m;
        m.model = *findModel(name);
        const EnvironmentLobes lobes = environmentRule(m.model).lobes(m, facing());
        const double albedo =
            std::string(name) == "phong" ? phongSkyAlbedo(m.h) : blinnSkyAlbedo(m.h);
        EXPECT_NEAR(lobes.specular.x, m.rs.x * albedo, 1e-12) << name;
        EXPECT_LT(lobes.specular.x, 0.25) << name << " at the default h = " << m.h;
    }
}

// A mirror at normal incidence reflects all of f0: A = 1, B = 0. At grazing incidence
// Schlick's F is 1 whatever f0, so A + B counts everything and A vanishes.
TEST(Environment, SplitSumTableAtItsLimits) {
    for (Distribution d : {Distribution::Beckmann, Distribution::Ggx}) {
        const glm::dvec2 mirror = splitSumBrdf(1.0, 0.0, d, 256);
        EXPECT_NEAR(mirror.x, 1.0, 1e-3);
        EXPECT_NEAR(mirror.y, 0.0, 1e-3);
        const glm::dvec2 grazing = splitSumBrdf(0.02, 0.0, d, 256);
        EXPECT_LT(grazing.x, 0.2);
        // Energy: with f0 = 1 the reflected fraction never exceeds 1.
        for (double m : {0.1, 0.5, 1.0}) {
            const glm::dvec2 ab = splitSumBrdf(0.5, m, d, 1024);
            EXPECT_LE(ab.x + ab.y, 1.0 + 1e-6) << m;
            EXPECT_GT(ab.x, 0.0);
        }
    }
}

// The cosine sampler's directions average to (0, 0, 2/3): the mean of cos over the cosine
// density; and every half vector lies in the upper hemisphere.
TEST(Environment, SamplersDrawFromTheirDensities) {
    const unsigned n = 4096;
    glm::dvec3 sum(0.0);
    for (unsigned i = 0; i < n; ++i) {
        const glm::dvec3 l = sampleCosine(hammersley(i, n));
        EXPECT_NEAR(glm::length(l), 1.0, 1e-12);
        sum += l;
        EXPECT_GE(sampleHalfVector(Distribution::Ggx, 0.5, hammersley(i, n)).z, 0.0);
    }
    EXPECT_NEAR(sum.z / n, 2.0 / 3.0, 1e-3);
    EXPECT_NEAR(sum.x / n, 0.0, 1e-3);
}

} // namespace
} // namespace shadelab::lighting
