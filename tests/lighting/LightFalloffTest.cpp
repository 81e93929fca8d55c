// SPDX-License-Identifier: MIT
// How a positional light falls off (LIGHTING.md, Notation): the attenuation
// 1 / (kc + kl d + kq d^2) and the spot's cone factor, with values worked out by hand.

#include <gtest/gtest.h>

#include <cmath>

#include "lighting/Attenuation.h"
#include "lighting/Spot.h"

namespace shadelab::lighting {
namespace {

TEST(LightFalloff, AttenuationIsOneOverTheQuadratic) {
    EXPECT_DOUBLE_EQ(attenuation({1.0, 0.0, 0.0}, 7.0), 1.0) << "kc = 1 alone: no falloff";
    // d = 10: 1 + 0.1 * 10 + 0.01 * 100 = 3.
    EXPECT_DOUBLE_EQ(attenuation({1.0, 0.1, 0.01}, 10.0), 1.0 / 3.0);
    // Pure inverse square: kq = 1, d = 2 gives 1/4.
    EXPECT_DOUBLE_EQ(attenuation({0.0, 0.0, 1.0}, 2.0), 0.25);
    // At the light itself only kc remains.
    EXPECT_DOUBLE_EQ(attenuation({0.5, 3.0, 9.0}, 0.0), 2.0);
}

TEST(LightFalloff, TheConeRampsLinearlyInTheCosine) {
    const double inner = std::cos(15.0 * M_PI / 180.0), outer = std::cos(20.0 * M_PI / 180.0);
    EXPECT_DOUBLE_EQ(spotFactor(1.0, inner, outer), 1.0) << "on the axis";
    EXPECT_DOUBLE_EQ(spotFactor(inner, inner, outer), 1.0) << "on the inner cone";
    EXPECT_DOUBLE_EQ(spotFactor(outer, inner, outer), 0.0) << "on the outer cone";
    EXPECT_NEAR(spotFactor(0.5 * (inner + outer), inner, outer), 0.5, 1e-12) << "halfway";
    EXPECT_DOUBLE_EQ(spotFactor(0.0, inner, outer), 0.0) << "at right angles";
}

TEST(LightFalloff, EqualConesAreTheCoursesHardEdgedReflector) {
    const double edge = std::cos(20.0 * M_PI / 180.0);
    EXPECT_DOUBLE_EQ(spotFactor(edge + 1e-9, edge, edge), 1.0);
    EXPECT_DOUBLE_EQ(spotFactor(edge, edge, edge), 1.0);
    EXPECT_DOUBLE_EQ(spotFactor(edge - 1e-9, edge, edge), 0.0);
}

} // namespace
} // namespace shadelab::lighting
