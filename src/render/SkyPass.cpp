// SPDX-License-Identifier: MIT
#include "render/SkyPass.h"

#include <glm/matrix.hpp>

#include "render/ShaderComposer.h"

namespace shadelab::render {

glm::mat4 SkyPass::inverseSkyViewProjection(const scene::CameraState& camera) {
    const glm::mat4 rotationOnly(glm::mat3(camera.view));
    return glm::inverse(camera.projection * rotationOnly);
}

SkyPass::SkyProgram& SkyPass::programFor(const ShaderSources& sources, scene::Sky::Kind kind) {
    if (builtFrom_ != &sources) {
        programs_.clear();
        builtFrom_ = &sources;
    }
    auto& slot = programs_[kind];
    if (!slot) {
        auto built = std::make_unique<SkyProgram>(
            SkyProgram{linkStages(composeSkyStage(sources, kind, GL_VERTEX_SHADER),
                                  composeSkyStage(sources, kind, GL_FRAGMENT_SHADER), "sky")});
        const auto at = [&built](const char* name) { return built->program.uniformLocation(name); };
        built->inverseViewProjection = at("uInverseViewProjection");
        built->anchored = at("uAnchored");
        built->eye = at("uEye");
        built->boxHalfSize = at("uBoxHalfSize");
        built->srgb = at("uSrgb");
        built->zenith = at("uZenith");
        built->horizon = at("uHorizon");
        built->nadir = at("uNadir");
        built->program.use();
        gl::Program::set(at("uSkyTexture"), 0);
        slot = std::move(built);
    }
    return *slot;
}

void SkyPass::bindSky(const scene::Sky& sky, const GradientUniforms& gradient,
                      TextureCache& textures) {
    switch (sky.kind) {
    case scene::Sky::Kind::Gradient:
        gl::Program::set(gradient.zenith, sky.zenith);
        gl::Program::set(gradient.horizon, sky.horizon);
        gl::Program::set(gradient.nadir, sky.nadir);
        break;
    case scene::Sky::Kind::Cubemap:
        textures.cube(sky.faces).bind(0);
        break;
    case scene::Sky::Kind::Dome:
        textures.dome(sky.dome).bind(0);
        break;
    }
}

gl::RenderState SkyPass::renderState() {
    gl::RenderState state;
    state.depthFunc = gl::DepthFunc::LessEqual; // the sky is at the far plane, where depth is 1
    state.depthWrite = false;
    return state;
}

void SkyPass::draw(const ShaderSources& sources, const scene::Sky& sky,
                   const scene::CameraState& camera, bool srgb, const SkyAnchor& anchor,
                   TextureCache& textures) {
    SkyProgram& sp = programFor(sources, sky.kind);
    if (!empty_) {
        empty_ = std::make_unique<gl::VertexArray>();
    }
    sp.program.use();
    // One program and a handful of uniforms a frame: the sky is not worth observing.
    gl::Program::set(sp.inverseViewProjection, inverseSkyViewProjection(camera));
    gl::Program::set(sp.anchored, anchor.anchored ? 1 : 0);
    gl::Program::set(sp.eye, camera.eye);
    gl::Program::set(sp.boxHalfSize, anchor.boxHalfSize);
    gl::Program::set(sp.srgb, srgb ? 1 : 0);
    bindSky(sky, {sp.zenith, sp.horizon, sp.nadir}, textures);
    empty_->bind();
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
}

} // namespace shadelab::render
