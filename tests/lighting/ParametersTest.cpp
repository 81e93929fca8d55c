// SPDX-License-Identifier: MIT
// The parameter table (lighting/Parameters.h) is the one place a material parameter is
// described: every model's keys are rows, every row reaches its own field and no other, the
// defaults lie in the valid ranges, and the presets are rows that only touch what their model
// reads.

#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include "lighting/Parameters.h"
#include "lighting/Registry.h"

namespace shadelab::lighting {
namespace {

TEST(Parameters, EveryKeyAModelReadsIsARowAndKeysAreUnique) {
    std::set<std::string_view> keys;
    for (const Parameter& p : parameters()) {
        EXPECT_TRUE(keys.insert(p.key).second) << "duplicate row " << p.key;
        EXPECT_EQ(findParameter(p.key), &p);
    }
    for (const ModelInfo& info : models()) {
        for (const std::string_view key : info.parameters) {
            EXPECT_NE(findParameter(key), nullptr) << info.name << " reads " << key;
        }
    }
    EXPECT_EQ(findParameter("color"), nullptr);
}

TEST(Parameters, EachRowHasTheMemberOfItsKindAndNoOther) {
    for (const Parameter& p : parameters()) {
        EXPECT_EQ(p.colour != nullptr, p.kind == ParameterKind::Colour) << p.key;
        EXPECT_EQ(p.scalar != nullptr, p.kind == ParameterKind::Scalar) << p.key;
        EXPECT_EQ(p.choice.get != nullptr, p.kind == ParameterKind::Choice) << p.key;
        EXPECT_EQ(p.choices.empty(), p.kind != ParameterKind::Choice) << p.key;
        EXPECT_FALSE(p.label.empty()) << p.key;
        EXPECT_FALSE(p.doc.empty()) << p.key;
    }
}

TEST(Parameters, SettingOneRowChangesItsFieldAndNoOtherRow) {
    for (const Parameter& changed : parameters()) {
        Material m;
        const Material before = m;
        const glm::vec3 value = changed.kind == ParameterKind::Choice
                                    ? glm::vec3(1.0f)
                                    : glm::vec3(0.125f, 0.25f, 0.5f);
        setValue(changed, m, value);
        const glm::vec3 expected =
            changed.kind == ParameterKind::Colour ? value : glm::vec3(value.x);
        EXPECT_EQ(valueOf(changed, m), expected) << changed.key;
        EXPECT_FALSE(m == before) << changed.key << " reached no field";
        for (const Parameter& other : parameters()) {
            if (&other != &changed) {
                EXPECT_EQ(valueOf(other, m), valueOf(other, before))
                    << "setting " << changed.key << " changed " << other.key;
            }
        }
    }
}

TEST(Parameters, TheDefaultsLieInTheValidRanges) {
    const Material defaults;
    for (const Parameter& p : parameters()) {
        const glm::vec3 v = valueOf(p, defaults);
        if (p.kind == ParameterKind::Choice) {
            EXPECT_FALSE(choiceName(p, defaults).empty()) << p.key;
            continue;
        }
        for (int i = 0; i < 3; ++i) {
            EXPECT_TRUE(p.valid.contains(v[i])) << p.key << " default " << v[i];
        }
        EXPECT_LT(p.slider.min, p.slider.max) << p.key;
    }
}

TEST(Parameters, ChoicesAreFoundByName) {
    const Parameter& d = *findParameter("distribution");
    EXPECT_EQ(findChoice(d, "beckmann"), 0);
    EXPECT_EQ(findChoice(d, "ggx"), 1);
    EXPECT_EQ(findChoice(d, "phong"), std::nullopt);
    Material m;
    setValue(d, m, glm::vec3(1.0f));
    EXPECT_EQ(m.distribution, Distribution::Ggx);
    EXPECT_EQ(choiceName(d, m), "ggx");
}

TEST(Parameters, RangesDescribeThemselvesAsTheErrorsSayThem) {
    EXPECT_EQ(findParameter("rd")->valid.describe(ParameterKind::Colour), "each >= 0");
    EXPECT_EQ(findParameter("h")->valid.describe(ParameterKind::Scalar), ">= 0");
    EXPECT_EQ(findParameter("roughness")->valid.describe(ParameterKind::Scalar), "> 0 and <= 1");
    EXPECT_EQ(findParameter("smoothness")->valid.describe(ParameterKind::Scalar), "in [0, 1]");
    EXPECT_EQ(findParameter("f0")->valid.describe(ParameterKind::Colour), "each in [0, 1]");
    EXPECT_EQ(findParameter("alphaX")->valid.describe(ParameterKind::Scalar), "> 0");
    EXPECT_FALSE(findParameter("roughness")->valid.contains(0.0));
    EXPECT_TRUE(findParameter("roughness")->valid.contains(1.0));
    EXPECT_TRUE(findParameter("h")->valid.contains(1e30));
}

TEST(Parameters, PresetRowsTouchOnlyWhatTheirModelReadsAndNeverRd) {
    for (ModelId id = 0; id < models().size(); ++id) {
        for (const PresetValue& row : model(id).preset.values) {
            const Parameter* p = findParameter(row.key);
            ASSERT_NE(p, nullptr) << model(id).name << " preset row " << row.key;
            EXPECT_NE(row.key, "rd") << model(id).name;
            EXPECT_TRUE(modelReads(id, row.key)) << model(id).name << " does not read " << row.key;
            for (int i = 0; i < 3; ++i) {
                EXPECT_TRUE(p->valid.contains(row.value[i])) << model(id).name << " " << row.key;
            }
        }
    }
}

} // namespace
} // namespace shadelab::lighting
