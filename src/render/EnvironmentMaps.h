// SPDX-License-Identifier: MIT
#pragma once
// The environment light's textures (docs/lighting.md, "Environment light"), made once per sky:
//   - the sky prefiltered by roughness, one cube map a distribution (Beckmann, and GGX only
//     when a material asks for it): mipmap level k holds roughness k / (levels - 1);
//   - its irradiance E(N), one small cube map;
//   - the split sum's table (A, B) for both distributions, from lighting::splitSumBrdf.
// The cube maps are drawn on the GPU (shaders/environment-filter.frag): the sky is already a
// texture there, and the GPU reads it as the sky pass does. The table does not depend on the
// sky and is computed once per process on the CPU. `shadelab bench --environment` measures the
// cost (docs/performance.md).

#include <array>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "gl/Program.h"
#include "gl/Texture.h"
#include "gl/VertexArray.h"
#include "lighting/Material.h"
#include "render/ShaderSources.h"
#include "render/TextureCache.h"
#include "scene/Scene.h"
#include "scene/Texture.h"

namespace shadelab::render {

// The units the lighting programs read the maps from (render/SurfaceMaps.h has 0 to 6).
namespace environmentUnit {
inline constexpr GLuint irradiance = 9;
inline constexpr GLuint brdf = 10;
// The draw's specular lobe (EnvironmentMaps::specularCubeOf), bound before each draw.
inline constexpr GLuint specularLobe = 11;
} // namespace environmentUnit

// One specular lobe of a material: its roughness and distribution (lighting::EnvironmentLobes).
struct EnvironmentLobe {
    float roughness = 1.0f;
    lighting::Distribution distribution = lighting::Distribution::Beckmann;
    auto operator<=>(const EnvironmentLobe&) const = default;
};

class EnvironmentMaps {
public:
    static constexpr int specularSide = 128; // level 0's side; level k's is 128 >> k
    static constexpr int levels = 5;         // roughness 0, 0.25, 0.5, 0.75, 1
    static constexpr int irradianceSide = 32;
    static constexpr int brdfSide = 32;
    static constexpr int samples = 384; // per texel
    // Below the first level's roughness, S changes too fast with m for a blend of two levels
    // (up to 20/255 from the brute-force integral at m = 0.1, measured): a material whose lobe
    // is narrower gets a cube of its own, prefiltered at its exact roughness.
    static constexpr float exactBelowRoughness = 0.25f;
    static constexpr int exactSide = 64;

    // The lobe a material's draws read from a cube of its own, if any: a specular lobe below
    // exactBelowRoughness, and no roughness map (whose m varies over the surface).
    static std::optional<EnvironmentLobe> exactLobeOf(const scene::SurfaceMaterial& surface);

    // Makes the maps of `sky` unless they are already made (the same sky, and GGX when
    // `needsGgx`), then binds them to their units. Leaves no framebuffer, program or texture
    // unit but those bound; the caller binds its target after.
    // `exact` lists the lobes that get a cube of their own (exactLobeOf of each object).
    void prepare(const ShaderSources& sources, const scene::Sky& sky, bool needsGgx,
                 const std::vector<EnvironmentLobe>& exact, TextureCache& textures);
    // The cube of one of the lobes prepare() was given.
    const gl::Texture& exactCube(const EnvironmentLobe& lobe) const { return *exact_.at(lobe); }

    // The cube a material's draws read their specular lobe from: the cube of its own lobe
    // `exact` (one prepare() was given; read at level 0), else the sky prefiltered for its
    // distribution (roughness m at mipmap level m * (levels - 1)). The renderer binds it to
    // environmentUnit::specularLobe for each draw, so that a fragment makes one cube lookup instead
    // of one for each cube and a choice among them: a software rasteriser pays for every lookup a
    // shader names.
    struct SpecularCube {
        const gl::Texture* cube;
        bool exact;
    };
    SpecularCube specularCubeOf(const scene::SurfaceMaterial& surface,
                                const std::optional<EnvironmentLobe>& exact) const;

    // How many times a map set was drawn, for the bench and the tests.
    int builds() const { return builds_; }
    // The next prepare() makes the maps again (the bench times it so).
    void invalidate() { sky_.reset(); }

private:
    struct FilterProgram {
        gl::Program program;
        GLint face = -1, size = -1, roughness = -1, distribution = -1, samples = -1,
              skyTexelSolidAngle = -1, zenith = -1, horizon = -1, nadir = -1;
    };
    FilterProgram& filterFor(const ShaderSources& sources, scene::Sky::Kind kind, bool irradiance);
    // Level k of `levelCount` holds roughness k / (levelCount - 1); a single level holds
    // `onlyRoughness`.
    void drawCube(FilterProgram& filter, const scene::Sky& sky, const gl::Texture& target, int side,
                  int levelCount, int distribution, float onlyRoughness, TextureCache& textures);
    bool sameSky(const scene::Sky& sky) const;

    std::map<std::pair<scene::Sky::Kind, bool>, std::unique_ptr<FilterProgram>> filters_;
    const ShaderSources* builtFrom_ = nullptr;
    std::unique_ptr<gl::VertexArray> empty_;
    std::optional<scene::Sky> sky_; // the sky the maps are of
    std::unique_ptr<gl::Texture> beckmann_, ggx_, irradiance_, brdf_;
    std::map<EnvironmentLobe, std::unique_ptr<gl::Texture>> exact_;
    int builds_ = 0;
};

} // namespace shadelab::render
