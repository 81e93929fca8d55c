// SPDX-License-Identifier: MIT
// The transfer functions of --exposure and --tonemap (docs/lighting.md), at values worked by
// hand. The default transform must be no transform at all: LIGHTING.md's output rule.

#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "lighting/Evaluate.h"

namespace shadelab::lighting {
namespace {

constexpr double kTolerance = 1e-12;

TEST(ToneMap, TheDefaultChangesNothing) {
    for (const double c : {-0.5, 0.0, 0.25, 1.0, 3.0}) {
        EXPECT_EQ(toDisplay(glm::dvec3(c), false), toDisplay(glm::dvec3(c), false, {}));
    }
    EXPECT_EQ(toDisplay(glm::dvec3(3.0), false).r, 1.0);
}

TEST(ToneMap, ExposureDoublesPerStop) {
    const DisplayTransform plusOne{1.0, ToneMap::None};
    EXPECT_NEAR(exposeAndToneMap(glm::dvec3(0.2), plusOne).r, 0.4, kTolerance);
    const DisplayTransform minusTwo{-2.0, ToneMap::None};
    EXPECT_NEAR(exposeAndToneMap(glm::dvec3(0.8), minusTwo).r, 0.2, kTolerance);
}

TEST(ToneMap, ReinhardIsXOverOnePlusX) {
    const DisplayTransform t{0.0, ToneMap::Reinhard};
    EXPECT_NEAR(exposeAndToneMap(glm::dvec3(1.0), t).r, 0.5, kTolerance);
    EXPECT_NEAR(exposeAndToneMap(glm::dvec3(3.0), t).r, 0.75, kTolerance);
    EXPECT_NEAR(exposeAndToneMap(glm::dvec3(0.0), t).r, 0.0, kTolerance);
}

TEST(ToneMap, AcesFitsTheFilmicCurve) {
    const DisplayTransform t{0.0, ToneMap::Aces};
    EXPECT_NEAR(exposeAndToneMap(glm::dvec3(0.0), t).r, 0.0, kTolerance);
    // x = 1: (2.51 + 0.03) / (2.43 + 0.59 + 0.14) = 2.54 / 3.16.
    EXPECT_NEAR(exposeAndToneMap(glm::dvec3(1.0), t).r, 2.54 / 3.16, kTolerance);
    EXPECT_GT(exposeAndToneMap(glm::dvec3(100.0), t).r, 1.0) << "it overshoots; the clamp ends it";
    EXPECT_EQ(toDisplay(glm::dvec3(100.0), false, t).r, 1.0);
}

TEST(ToneMap, NamesRoundTrip) {
    for (const ToneMap t : {ToneMap::None, ToneMap::Reinhard, ToneMap::Aces}) {
        EXPECT_EQ(findToneMap(toneMapName(t)), t);
    }
    EXPECT_FALSE(findToneMap("filmic"));
}

// The one list that the command line, the viewer's menu and the page show: every tone map, in
// the enum's order, by the names findToneMap reads.
TEST(ToneMap, TheNameListIsTheEnumsInOrder) {
    const std::vector<std::string> names = toneMapNames();
    ASSERT_EQ(names.size(), std::size(allToneMaps));
    for (std::size_t i = 0; i < names.size(); ++i) {
        EXPECT_EQ(findToneMap(names[i]), allToneMaps[i]);
    }
    EXPECT_EQ(names, (std::vector<std::string>{"none", "reinhard", "aces"}));
}

} // namespace
} // namespace shadelab::lighting
