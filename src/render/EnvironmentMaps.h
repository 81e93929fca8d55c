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

#include "gl/Program.h"
#include "gl/Texture.h"
#include "gl/VertexArray.h"
#include "render/ShaderSources.h"
#include "render/TextureCache.h"
#include "scene/Texture.h"

namespace shadelab::render {

// The units the lighting programs read the maps from (render/SurfaceMaps.h has 0 to 6).
namespace environmentUnit {
inline constexpr GLuint beckmann = 7;
inline constexpr GLuint ggx = 8;
inline constexpr GLuint irradiance = 9;
inline constexpr GLuint brdf = 10;
} // namespace environmentUnit

class EnvironmentMaps {
public:
    static constexpr int specularSide = 128; // level 0's side; level k's is 128 >> k
    static constexpr int levels = 5;         // roughness 0, 0.25, 0.5, 0.75, 1
    static constexpr int irradianceSide = 32;
    static constexpr int brdfSide = 32;
    static constexpr int samples = 384; // per texel

    // Makes the maps of `sky` unless they are already made (the same sky, and GGX when
    // `needsGgx`), then binds them to their units. Leaves no framebuffer, program or texture
    // unit but those bound; the caller binds its target after.
    void prepare(const ShaderSources& sources, const scene::Sky& sky, bool needsGgx,
                 TextureCache& textures);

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
    void drawCube(FilterProgram& filter, const scene::Sky& sky, const gl::Texture& target,
                  int side, int levelCount, int distribution, TextureCache& textures);
    bool sameSky(const scene::Sky& sky) const;

    std::map<std::pair<scene::Sky::Kind, bool>, std::unique_ptr<FilterProgram>> filters_;
    const ShaderSources* builtFrom_ = nullptr;
    std::unique_ptr<gl::VertexArray> empty_;
    std::optional<scene::Sky> sky_; // the sky the maps are of
    std::unique_ptr<gl::Texture> beckmann_, ggx_, irradiance_, brdf_;
    int builds_ = 0;
};

} // namespace shadelab::render
