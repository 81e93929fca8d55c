// SPDX-License-Identifier: MIT
// Every surface program a scene can reach, composed and linked, with and without a geometry
// stage (the browser's path, gl/Capabilities.h): every model x shading x textured x instanced
// x shadows x map bit (none, or each one alone) x alpha mode x environment light. A stage that
// declares a varying the next stage does not, or with another type, array size or qualifier,
// fails to compile or link here, headless, before any picture is drawn.
//
// Variants whose composed stages are equal (the shading modes that never have a geometry stage;
// the lighting maps outside Phong shading; the environment light of a model without lights) are
// linked once: 16,128 variants (1,008 per model, with and without a geometry stage), 5,760
// distinct programs. One test per model and geometry stage, so ctest runs them side by side: on
// llvmpipe here (2 cores shared with other builds) all 16 took 81 s in one process, 21 s of it
// on the CPU (about 40 % compiling, 60 % linking).

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "GlTestEnvironment.h"
#include "gl/Capabilities.h"
#include "gl/Program.h"
#include "gl/Shader.h"
#include "lighting/Registry.h"
#include "lighting/Terms.h"
#include "render/ShaderComposer.h"
#include "render/SurfaceMaps.h"
#include "render/Transparency.h"

namespace shadelab {
namespace {

constexpr std::uint8_t mapSettings[] = {0,
                                        render::mapBit::normal,
                                        render::mapBit::specular,
                                        render::mapBit::roughness,
                                        render::mapBit::occlusion,
                                        render::mapBit::emissiveMap,
                                        render::mapBit::emission};
constexpr std::uint8_t alphaModes[] = {render::alphaVariant::opaque, render::alphaVariant::blend,
                                       render::alphaVariant::mask};

std::string describe(lighting::ModelId model, lighting::Shading shading,
                     const render::ShaderVariant& v, bool geometryStage) {
    return std::string(lighting::model(model).name) + "/" +
           std::string(lighting::shadingName(shading)) + (v.textured ? " textured" : "") +
           (v.instanced ? " instanced" : "") + (v.shadows.any() ? " shadows" : "") +
           " maps=" + std::to_string(v.maps) + " alpha=" + std::to_string(v.alpha) +
           (v.environment ? " environment" : "") + (geometryStage ? "" : " (no geometry stage)");
}

// Four slots, one of each kind and a second orthographic one, with a 2 x 2 grid: every kind's
// code at once. ShadowLayoutsLink below links the other layouts for one model.
constexpr render::ShadowLayout everyShadowKind{
    .slots = 4,
    .kinds = {render::ShadowKind::Orthographic, render::ShadowKind::Perspective,
              render::ShadowKind::Cube, render::ShadowKind::Orthographic},
    .taps = 2};

// Every variant of one model, for the capabilities in force now.
template <typename Visit> void forEachVariant(Visit visit) {
    for (lighting::Shading shading :
         {lighting::Shading::Flat, lighting::Shading::Gouraud, lighting::Shading::Phong}) {
        for (int bits = 0; bits < 8; ++bits) { // textured, instanced, shadows
            for (std::uint8_t maps : mapSettings) {
                for (std::uint8_t alpha : alphaModes) {
                    for (bool environment : {false, true}) {
                        render::ShaderVariant v;
                        v.textured = (bits & 1) != 0;
                        v.instanced = (bits & 2) != 0;
                        v.shadows = (bits & 4) != 0 ? everyShadowKind : render::ShadowLayout{};
                        v.maps = maps;
                        v.alpha = alpha;
                        v.environment = environment;
                        visit(shading, v);
                    }
                }
            }
        }
    }
}
constexpr std::size_t variantsPerModel = 3 * 8 * std::size(mapSettings) * std::size(alphaModes) * 2;

// A program's stages: their kinds and composed texts, for the capabilities in force now.
struct Stages {
    std::vector<GLenum> kinds;
    std::vector<std::string> texts;
    std::vector<std::vector<std::string>> sourceNames; // for the files and lines of an error
};

Stages composed(const render::ShaderSources& sources, lighting::ModelId model,
                lighting::Shading shading, const render::ShaderVariant& variant) {
    Stages stages{render::stagesFor(shading), {}, {}};
    for (GLenum stage : stages.kinds) {
        render::ComposedSource source =
            render::composeStage(sources, model, shading, stage, variant);
        stages.texts.push_back(std::move(source.text));
        stages.sourceNames.push_back(std::move(source.sourceNames));
    }
    return stages;
}

struct Tally {
    std::size_t variants = 0;
    std::size_t linked = 0;
    double compileSeconds = 0.0;
    double linkSeconds = 0.0;
    std::vector<std::string> failures;
};

double since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Compiles and links one program's stages; a failure is recorded with the variant's name.
void link(const Stages& stages, const std::string& label, Tally& tally) {
    try {
        auto start = std::chrono::steady_clock::now();
        std::vector<std::unique_ptr<gl::Shader>> shaders;
        for (std::size_t i = 0; i < stages.kinds.size(); ++i) {
            shaders.push_back(std::make_unique<gl::Shader>(stages.kinds[i], stages.texts[i],
                                                           stages.sourceNames[i]));
        }
        tally.compileSeconds += since(start);
        start = std::chrono::steady_clock::now();
        const gl::Program program =
            shaders.size() == 3
                ? gl::Program({shaders[0].get(), shaders[1].get(), shaders[2].get()}, label)
                : gl::Program({shaders[0].get(), shaders[1].get()}, label);
        tally.linkSeconds += since(start);
        ++tally.linked;
    } catch (const gl::ShaderError& e) {
        tally.failures.push_back(label + ": " + e.what());
    }
}

// One model, with the geometry stage or without it (the browser's path): every variant
// composed, and each distinct program linked once. Without a geometry stage only flat
// shading composes differently; a program equal to the desktop's is the other case's to link.
class VariantLink : public ::testing::TestWithParam<std::tuple<std::size_t, bool>> {};

TEST_P(VariantLink, EveryVariantComposesAndLinks) {
    testing::glContext();
    const auto model = static_cast<lighting::ModelId>(std::get<0>(GetParam()));
    const bool geometryStage = std::get<1>(GetParam());
    const auto start = std::chrono::steady_clock::now();
    const auto sources = render::embeddedShaderSources();
    std::set<std::vector<std::string>> seen;
    Tally tally;
    forEachVariant([&](lighting::Shading shading, const render::ShaderVariant& variant) {
        ++tally.variants;
        gl::Capabilities capabilities = gl::capabilities();
        capabilities.geometryShaders = geometryStage;
        gl::overrideCapabilities(capabilities);
        const Stages stages = composed(*sources, model, shading, variant);
        gl::restoreCapabilities();
        if (!geometryStage && stages.texts == composed(*sources, model, shading, variant).texts) {
            return;
        }
        if (seen.insert(stages.texts).second) {
            link(stages, describe(model, shading, variant, geometryStage), tally);
        }
    });
    std::printf("[ variants  ] %s%s: %zu variants, %zu distinct programs linked in %.1f s "
                "(compiling %.1f s, linking %.1f s)\n",
                std::string(lighting::model(model).name).c_str(),
                geometryStage ? "" : " without a geometry stage", tally.variants, tally.linked,
                since(start), tally.compileSeconds, tally.linkSeconds);
    EXPECT_EQ(tally.variants, variantsPerModel);
    EXPECT_GT(tally.linked, 0u);
    for (std::size_t i = 0; i < tally.failures.size() && i < 5; ++i) {
        ADD_FAILURE() << tally.failures[i];
    }
    EXPECT_TRUE(tally.failures.empty()) << tally.failures.size() << " programs failed";
}

INSTANTIATE_TEST_SUITE_P(
    EveryModel, VariantLink,
    ::testing::Combine(::testing::Range<std::size_t>(0, lighting::models().size()),
                       ::testing::Bool()),
    [](const ::testing::TestParamInfo<std::tuple<std::size_t, bool>>& info) {
        std::string name(
            lighting::model(static_cast<lighting::ModelId>(std::get<0>(info.param))).name);
        std::replace(name.begin(), name.end(), '-', '_');
        return name + (std::get<1>(info.param) ? "" : "_without_geometry_stage");
    });

// The shadow layouts (render/ShadowLayout.h) beside the one of the matrix above: each kind of
// map in each of the four slots, with one tap, the default 2 x 2 grid and the widest (radius
// 8), in every shading mode, with and without a geometry stage, for a model with lights.
TEST(ShadowLayoutsLink, EveryKindInEverySlotWithEveryGrid) {
    testing::glContext();
    const auto sources = render::embeddedShaderSources();
    std::set<std::vector<std::string>> seen;
    Tally tally;
    for (std::uint8_t slot = 0; slot < render::maxShadowLights; ++slot) {
        for (render::ShadowKind kind :
             {render::ShadowKind::Orthographic, render::ShadowKind::Perspective,
              render::ShadowKind::Cube}) {
            for (std::uint8_t taps : {1, 2, 8}) {
                render::ShaderVariant v;
                v.shadows.slots = static_cast<std::uint8_t>(slot + 1);
                v.shadows.kinds[slot] = kind;
                v.shadows.taps = taps;
                for (lighting::Shading shading :
                     {lighting::Shading::Flat, lighting::Shading::Gouraud,
                      lighting::Shading::Phong}) {
                    for (bool geometryStage : {true, false}) {
                        gl::Capabilities capabilities = gl::capabilities();
                        capabilities.geometryShaders = geometryStage;
                        gl::overrideCapabilities(capabilities);
                        const Stages stages =
                            composed(*sources, lighting::defaultModel(), shading, v);
                        gl::restoreCapabilities();
                        ++tally.variants;
                        if (seen.insert(stages.texts).second) {
                            link(stages,
                                 describe(lighting::defaultModel(), shading, v, geometryStage) +
                                     " slots=" + std::to_string(v.shadows.slots) +
                                     " kind=" + std::to_string(static_cast<int>(kind)) +
                                     " taps=" + std::to_string(taps),
                                 tally);
                        }
                    }
                }
            }
        }
    }
    EXPECT_EQ(tally.variants, 4u * 3u * 3u * 3u * 2u);
    EXPECT_GT(tally.linked, 4u * 3u * 3u * 3u); // each layout composes differently in each mode
    for (std::size_t i = 0; i < tally.failures.size() && i < 5; ++i) {
        ADD_FAILURE() << tally.failures[i];
    }
    EXPECT_TRUE(tally.failures.empty()) << tally.failures.size() << " programs failed";
}

// Term views (docs/lighting.md, "Term views") beside the matrix above, which is all `all`: each
// part alone, for every model in every mode, with and without a geometry stage, textured, with
// shadows, the sky's light and emission, where the most of the parts' code is at once. A term
// view is a program of its own, and `all` composes none of its defines.
TEST(TermViewsLink, EveryPartOfEveryModel) {
    testing::glContext();
    const auto sources = render::embeddedShaderSources();
    Tally tally;
    for (const lighting::Term term : lighting::allTerms) {
        for (std::size_t m = 0; m < lighting::models().size(); ++m) {
            const auto model = static_cast<lighting::ModelId>(m);
            for (lighting::Shading shading :
                 {lighting::Shading::Flat, lighting::Shading::Gouraud, lighting::Shading::Phong}) {
                for (bool geometryStage : {true, false}) {
                    render::ShaderVariant v;
                    v.textured = true;
                    v.shadows = everyShadowKind;
                    v.environment = true;
                    v.maps = render::mapBit::emission;
                    v.term = term;
                    gl::Capabilities capabilities = gl::capabilities();
                    capabilities.geometryShaders = geometryStage;
                    gl::overrideCapabilities(capabilities);
                    const Stages stages = composed(*sources, model, shading, v);
                    gl::restoreCapabilities();
                    ++tally.variants;
                    const bool defines =
                        stages.texts.front().find("#define TERM_VIEW") != std::string::npos;
                    EXPECT_EQ(defines, term != lighting::Term::All);
                    link(stages,
                         describe(model, shading, v, geometryStage) +
                             " term=" + std::string(lighting::termName(term)),
                         tally);
                }
            }
        }
    }
    EXPECT_EQ(tally.variants, std::size(lighting::allTerms) * lighting::models().size() * 3u * 2u);
    for (std::size_t i = 0; i < tally.failures.size() && i < 5; ++i) {
        ADD_FAILURE() << tally.failures[i];
    }
    EXPECT_TRUE(tally.failures.empty()) << tally.failures.size() << " programs failed";
}

} // namespace
} // namespace shadelab
