// SPDX-License-Identifier: MIT
// The presets of the registry (lighting::Preset): what each changes, what it leaves alone, and
// that the three models the defaults misrepresent look like themselves with theirs. The
// defaults of LIGHTING.md stay those of Material (and so of a scene file).

#include <array>
#include <cstdio>

#include <gtest/gtest.h>

#include "TestSupport.h"
#include "lighting/Evaluate.h"
#include "lighting/Registry.h"

namespace shadelab::lighting {
namespace {

using namespace test;

// A material whose every parameter differs from both the defaults and every preset, so any
// parameter a preset touches shows.
Material unusual(ModelId model) {
    Material m;
    m.model = model;
    m.shading = Shading::Gouraud;
    m.ra = glm::vec3(0.3f);
    m.rd = glm::vec3(0.9f, 0.2f, 0.1f);
    m.rs = glm::vec3(0.7f);
    m.h = 7.0f;
    m.roughness = 0.55f;
    m.f0 = glm::vec3(0.2f);
    m.distribution = Distribution::Ggx;
    m.smoothness = 0.25f;
    m.metalness = 0.6f;
    m.transparency = 0.3f;
    m.alphaX = 0.7f;
    m.alphaY = 0.9f;
    m.nu = 3.0f;
    m.nv = 5.0f;
    return m;
}

bool reads(ModelId id, std::string_view key) {
    for (const std::string_view k : model(id).parameters) {
        if (k == key) {
            return true;
        }
    }
    return false;
}

TEST(Presets, TheDefaultsStayLightingMds) {
    const Material m;
    EXPECT_EQ(m.rs, glm::vec3(1.0f));
    EXPECT_FLOAT_EQ(m.roughness, 0.3f);
    EXPECT_FLOAT_EQ(m.smoothness, 0.5f);
    EXPECT_FLOAT_EQ(m.h, 32.0f);
}

TEST(Presets, KeepTheModelTheShadingAndTheColourAndTouchOnlyWhatTheModelReads) {
    for (ModelId id = 0; id < models().size(); ++id) {
        const Material before = unusual(id);
        const Material after = withPreset(before);
        const std::string name(model(id).name);
        EXPECT_EQ(after.model, id) << name;
        EXPECT_EQ(after.shading, Shading::Gouraud) << name;
        EXPECT_EQ(after.rd, before.rd) << name << ": rd is the object's colour, kept";
        if (!reads(id, "rs")) {
            EXPECT_EQ(after.rs, before.rs) << name;
        }
        if (!reads(id, "h")) {
            EXPECT_EQ(after.h, before.h) << name;
        }
        if (!reads(id, "roughness")) {
            EXPECT_EQ(after.roughness, before.roughness) << name;
        }
        if (!reads(id, "smoothness")) {
            EXPECT_EQ(after.smoothness, before.smoothness) << name;
        }
        if (!reads(id, "nu")) {
            EXPECT_EQ(after.nu, before.nu) << name;
        }
        // Applying a preset twice changes nothing more.
        const Material twice = withPreset(after);
        EXPECT_EQ(twice.rs, after.rs) << name;
        EXPECT_EQ(twice.h, after.h) << name;
        EXPECT_EQ(twice.roughness, after.roughness) << name;
    }
}

TEST(Presets, TheValuesOfTheIssue) {
    const Material as = withPreset(materialFor("ashikhmin-shirley"));
    EXPECT_EQ(as.rs, glm::vec3(0.05f));
    const Material ct = withPreset(materialFor("cook-torrance"));
    EXPECT_FLOAT_EQ(ct.roughness, 0.1f);
    const Material st = withPreset(materialFor("strauss"));
    EXPECT_FLOAT_EQ(st.smoothness, 0.8f);
    ASSERT_TRUE(model(*findModel("strauss")).preset.ambient.has_value());
    EXPECT_FLOAT_EQ(*model(*findModel("strauss")).preset.ambient, 0.2f);
    // Only Strauss changes the scene's ambient: the other models' A is ra-weighted already.
    for (ModelId id = 0; id < models().size(); ++id) {
        if (model(id).name != "strauss") {
            EXPECT_FALSE(model(id).preset.ambient.has_value()) << model(id).name;
        }
    }
}

// The mirror direction of a light 30 degrees off the normal: where a highlight peaks.
struct Mirror {
    SurfacePoint point{kN, kT, kB, tiltedTowardsT(-30.0)};
    std::array<LightSample, 1> light{LightSample{tiltedTowardsT(30.0), glm::dvec3(1.0)}};
};

double specularPeak(const Material& m) {
    const Mirror mirror;
    Material diffuseOnly = m;
    diffuseOnly.rs = glm::vec3(0.0f);
    const glm::dvec3 all = evaluate(m, mirror.point, mirror.light, glm::dvec3(0.0));
    const glm::dvec3 diffuse = evaluate(diffuseOnly, mirror.point, mirror.light, glm::dvec3(0.0));
    return (all - diffuse).y;
}

TEST(Presets, CookTorrancesHighlightBecomesVisible) {
    const double before = specularPeak(materialFor("cook-torrance"));
    const double after = specularPeak(withPreset(materialFor("cook-torrance")));
    std::printf("[ measured ] cook-torrance highlight peak: %.3f (default) -> %.3f (preset)\n",
                before, after);
    EXPECT_LT(before, 0.15) << "the default's highlight is about 1/8 of the range";
    EXPECT_GT(after, 0.5) << "the preset's reaches at least half of it";
}

TEST(Presets, AshikhminShirleyGetsItsDiffuseBack) {
    // Light along N, eye at 60 degrees: H is 30 degrees off N, where a lobe of exponent 10^4
    // leaves nothing, so what remains is the diffuse term that (1 - Rs) weights.
    const SurfacePoint point{kN, kT, kB, tiltedTowardsT(60.0)};
    const std::array light{LightSample{kN, glm::dvec3(1.0)}};
    Material noSpecularLobe = materialFor("ashikhmin-shirley");
    noSpecularLobe.nu = noSpecularLobe.nv = 10000.0f; // a lobe too narrow to reach this V
    const double before = evaluate(noSpecularLobe, point, light, glm::dvec3(0.0)).y;
    const double after = evaluate(withPreset(noSpecularLobe), point, light, glm::dvec3(0.0)).y;
    std::printf("[ measured ] ashikhmin-shirley diffuse, L = N and V at 60 degrees: %.3f -> %.3f\n",
                before, after);
    EXPECT_LT(before, 1e-3) << "rs = 1 leaves no diffuse term";
    EXPECT_GT(after, 0.2) << "rs = 0.05 gives the body its colour";
}

TEST(Presets, StraussGetsAShadowSide) {
    const ModelInfo& strauss = model(*findModel("strauss"));
    const Material defaults = materialFor("strauss");
    const Material preset = withPreset(defaults);
    // The ambient term A alone is what the side away from the light shows.
    const double before = strauss.ambient(defaults, glm::dvec3(1.0)).y / defaults.rd.y;
    const double after =
        strauss.ambient(preset, glm::dvec3(*strauss.preset.ambient)).y / preset.rd.y;
    std::printf("[ measured ] strauss shadow side, as a share of rd: %.3f -> %.3f\n", before,
                after);
    EXPECT_GT(before, 0.8) << "Ia = 1 lights the unlit side nearly as much as the lit one";
    EXPECT_LT(after, 0.15);
}

} // namespace
} // namespace shadelab::lighting
