// SPDX-License-Identifier: MIT
#include "render/EnvironmentMaps.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "gl/TextureFramebuffer.h"
#include "lighting/Environment.h"
#include "render/Pass.h"
#include "render/ShaderComposer.h"
#include "render/SkyPass.h"

namespace shadelab::render {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr unsigned kBrdfSamples = 1024;

// The split sum's table, texel (i, j) at N.V = i / (side - 1), m = j / (side - 1): Beckmann's
// (A, B) in red and green, GGX's in blue and alpha. The same for every sky: made once.
const std::vector<float>& brdfTable(int side) {
    static const std::vector<float> table = [side] {
        std::vector<float> texels(static_cast<std::size_t>(side * side * 4));
        for (int j = 0; j < side; ++j) {
            for (int i = 0; i < side; ++i) {
                const double nv = static_cast<double>(i) / (side - 1);
                const double m = static_cast<double>(j) / (side - 1);
                const glm::dvec2 b =
                    lighting::splitSumBrdf(nv, m, lighting::Distribution::Beckmann, kBrdfSamples);
                const glm::dvec2 g =
                    lighting::splitSumBrdf(nv, m, lighting::Distribution::Ggx, kBrdfSamples);
                float* texel = &texels[static_cast<std::size_t>((j * side + i) * 4)];
                texel[0] = static_cast<float>(b.x);
                texel[1] = static_cast<float>(b.y);
                texel[2] = static_cast<float>(g.x);
                texel[3] = static_cast<float>(g.y);
            }
        }
        return texels;
    }();
    return table;
}

// The solid angle of one texel of the sky image's base level, for the filter's mipmap choice.
float skyTexelSolidAngle(const scene::Sky& sky) {
    if (sky.kind == scene::Sky::Kind::Cubemap && sky.faces[0]) {
        const double side = sky.faces[0]->image.width();
        return static_cast<float>(4.0 * kPi / (6.0 * side * side));
    }
    if (sky.kind == scene::Sky::Kind::Dome && sky.dome) {
        const double texels =
            static_cast<double>(sky.dome->image.width()) * sky.dome->image.height();
        return static_cast<float>(4.0 * kPi / texels);
    }
    return 1.0f;
}

} // namespace

EnvironmentMaps::FilterProgram& EnvironmentMaps::filterFor(const ShaderSources& sources,
                                                           scene::Sky::Kind kind, bool irradiance) {
    if (builtFrom_ != &sources) {
        filters_.clear();
        builtFrom_ = &sources;
    }
    auto& slot = filters_[{kind, irradiance}];
    if (!slot) {
        auto built = std::make_unique<FilterProgram>(FilterProgram{
            linkStages(composeEnvironmentFilterStage(sources, kind, irradiance, GL_VERTEX_SHADER),
                       composeEnvironmentFilterStage(sources, kind, irradiance, GL_FRAGMENT_SHADER),
                       "environment filter")});
        const auto at = [&built](const char* name) { return built->program.uniformLocation(name); };
        built->face = at("uFace");
        built->size = at("uSize");
        built->roughness = at("uRoughness");
        built->distribution = at("uDistribution");
        built->samples = at("uSamples");
        built->skyTexelSolidAngle = at("uSkyTexelSolidAngle");
        built->zenith = at("uZenith");
        built->horizon = at("uHorizon");
        built->nadir = at("uNadir");
        built->program.use();
        gl::Program::set(at("uSkyTexture"), 0);
        slot = std::move(built);
    }
    return *slot;
}

void EnvironmentMaps::drawCube(FilterProgram& filter, const scene::Sky& sky,
                               const gl::Texture& target, int side, int levelCount,
                               int distribution, float onlyRoughness, TextureCache& textures) {
    filter.program.use();
    SkyPass::bindSky(sky, {filter.zenith, filter.horizon, filter.nadir}, textures);
    gl::Program::set(filter.distribution, distribution);
    gl::Program::set(filter.skyTexelSolidAngle, skyTexelSolidAngle(sky));
    gl::TextureFramebuffer framebuffer;
    // Every texel of every face is computed: no depth, no culling.
    gl::RenderState state;
    state.depthTest = false;
    for (int level = 0; level < levelCount; ++level) {
        const int size = side >> level;
        const float roughness =
            levelCount > 1 ? static_cast<float>(level) / (levelCount - 1) : onlyRoughness;
        // A mirror's lobe is one direction: one sample gives it (384 cost 3/4 of the build).
        const bool mirror = levelCount > 1 && level == 0;
        gl::Program::set(filter.samples, mirror ? 1 : samples);
        gl::Program::set(filter.size, static_cast<float>(size));
        gl::Program::set(filter.roughness, roughness);
        for (int face = 0; face < 6; ++face) {
            const GLenum side = GL_TEXTURE_CUBE_MAP_POSITIVE_X + static_cast<GLenum>(face);
            const Pass pass([&] { framebuffer.attach(target, side, level, size); }, {}, state);
            gl::Program::set(filter.face, face);
            empty_->bind();
            glDrawArrays(GL_TRIANGLES, 0, 3);
        }
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

bool EnvironmentMaps::sameSky(const scene::Sky& sky) const {
    return sky_ && sky_->kind == sky.kind && sky_->zenith == sky.zenith &&
           sky_->horizon == sky.horizon && sky_->nadir == sky.nadir && sky_->faces == sky.faces &&
           sky_->dome == sky.dome;
}

namespace {

// The lobes of a material seen head on: their roughness and distribution depend on the
// material only, not on the frame (shaders/environment.glsl's rules are their twins).
lighting::EnvironmentLobes headOnLobes(const scene::SurfaceMaterial& surface) {
    const lighting::Frame facing{{0, 0, 1}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, 1}};
    return lighting::environmentRule(surface.params.model).lobes(surface.params, facing);
}

} // namespace

std::optional<EnvironmentLobe> EnvironmentMaps::exactLobeOf(const scene::SurfaceMaterial& surface) {
    if (surface.maps.roughness) {
        return std::nullopt;
    }
    const lighting::EnvironmentLobes lobes = headOnLobes(surface);
    if (lobes.specular == glm::dvec3(0.0) || lobes.roughness >= exactBelowRoughness) {
        return std::nullopt;
    }
    return EnvironmentLobe{static_cast<float>(lobes.roughness), lobes.distribution};
}

EnvironmentMaps::SpecularCube
EnvironmentMaps::specularCubeOf(const scene::SurfaceMaterial& surface,
                                const std::optional<EnvironmentLobe>& exact) const {
    if (exact) {
        return {&exactCube(*exact), true};
    }
    // prepare() makes the GGX cube whenever a material of the scene draws with GGX.
    const bool ggx = headOnLobes(surface).distribution == lighting::Distribution::Ggx && ggx_;
    return {ggx ? ggx_.get() : beckmann_.get(), false};
}

void EnvironmentMaps::prepare(const ShaderSources& sources, const scene::Sky& sky, bool needsGgx,
                              const std::vector<EnvironmentLobe>& exact, TextureCache& textures) {
    const bool fresh = !sameSky(sky) || builtFrom_ != &sources;
    const bool missingExact = std::any_of(
        exact.begin(), exact.end(), [this](const auto& lobe) { return exact_.count(lobe) == 0; });
    if (fresh || (needsGgx && !ggx_) || missingExact) {
        if (!empty_) {
            empty_ = std::make_unique<gl::VertexArray>();
        }
        if (fresh) {
            ggx_.reset();
            exact_.clear();
            beckmann_ =
                std::make_unique<gl::Texture>(gl::Texture::halfFloatCube(specularSide, levels));
            drawCube(filterFor(sources, sky.kind, false), sky, *beckmann_, specularSide, levels, 0,
                     0.0f, textures);
            irradiance_ =
                std::make_unique<gl::Texture>(gl::Texture::halfFloatCube(irradianceSide, 1));
            drawCube(filterFor(sources, sky.kind, true), sky, *irradiance_, irradianceSide, 1, 0,
                     0.0f, textures);
        }
        if (needsGgx && !ggx_) {
            ggx_ = std::make_unique<gl::Texture>(gl::Texture::halfFloatCube(specularSide, levels));
            drawCube(filterFor(sources, sky.kind, false), sky, *ggx_, specularSide, levels, 1, 0.0f,
                     textures);
        }
        for (const EnvironmentLobe& lobe : exact) {
            auto& cube = exact_[lobe];
            if (!cube) {
                cube = std::make_unique<gl::Texture>(gl::Texture::halfFloatCube(exactSide, 1));
                drawCube(filterFor(sources, sky.kind, false), sky, *cube, exactSide, 1,
                         lobe.distribution == lighting::Distribution::Ggx ? 1 : 0, lobe.roughness,
                         textures);
            }
        }
        // Lobes no longer drawn (a slider dragged through many roughnesses) are let go.
        if (exact_.size() > exact.size() + 16) {
            std::erase_if(exact_, [&exact](const auto& entry) {
                return std::find(exact.begin(), exact.end(), entry.first) == exact.end();
            });
        }
        sky_ = sky;
        ++builds_;
    }
    if (!brdf_) {
        brdf_ = std::make_unique<gl::Texture>(
            gl::Texture::halfFloat2D(brdfSide, brdfSide, brdfTable(brdfSide).data()));
    }
    irradiance_->bind(environmentUnit::irradiance);
    brdf_->bind(environmentUnit::brdf);
    beckmann_->bind(environmentUnit::specularLobe); // never an unbound unit, until a draw binds
    glActiveTexture(GL_TEXTURE0);
}

} // namespace shadelab::render
