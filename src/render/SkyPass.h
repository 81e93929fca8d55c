// SPDX-License-Identifier: MIT
#pragma once
// Draws a scene's sky after its objects: one full-screen triangle at the far plane, with the
// depth test at GL_LEQUAL and depth writes off, so it fills exactly the pixels no object
// covered. One program per kind of sky, built when first needed.

#include <map>
#include <memory>
#include <optional>

#include <glm/mat4x4.hpp>

#include "gl/Program.h"
#include "gl/RenderState.h"
#include "gl/VertexArray.h"
#include "render/ShaderSources.h"
#include "render/TextureCache.h"
#include "scene/Camera.h"
#include "scene/Texture.h"

namespace shadelab::render {

// How the viewer's K key shows the sky: anchored to a cube around the world origin.
struct SkyAnchor {
    bool anchored = false;
    float boxHalfSize = 20.0f; // world units
};

class SkyPass {
public:
    // The view without its translation: how the sky is seen, for the CPU reference too.
    static glm::mat4 inverseSkyViewProjection(const scene::CameraState& camera);

    // A sky program's sky: a gradient's three colours in its uniforms, or the image on unit 0.
    // The environment maps' filter reads the sky the same way (render/EnvironmentMaps.h).
    struct GradientUniforms {
        GLint zenith = -1, horizon = -1, nadir = -1;
    };
    static void bindSky(const scene::Sky& sky, const GradientUniforms& gradient,
                        TextureCache& textures);

    // The state of the pass that draws it (render/Pass.h): tested against the far plane,
    // writing no depth, so it covers only the pixels no object did.
    static gl::RenderState renderState();
    // Draws within a pass begun with renderState().
    void draw(const ShaderSources& sources, const scene::Sky& sky, const scene::CameraState& camera,
              bool srgb, const SkyAnchor& anchor, TextureCache& textures);

private:
    struct SkyProgram {
        gl::Program program;
        GLint inverseViewProjection = -1, anchored = -1, eye = -1, boxHalfSize = -1, srgb = -1,
              zenith = -1, horizon = -1, nadir = -1;
    };
    SkyProgram& programFor(const ShaderSources& sources, scene::Sky::Kind kind);

    std::map<scene::Sky::Kind, std::unique_ptr<SkyProgram>> programs_;
    const ShaderSources* builtFrom_ = nullptr; // new sources (the viewer's reload) rebuild them
    std::unique_ptr<gl::VertexArray>
        empty_; // core profile draws need a VAO, even with no attributes
};

} // namespace shadelab::render
