// SPDX-License-Identifier: MIT
#pragma once
// One linked program for one model x shading pair, with typed setters over uniform locations
// that are looked up once, after linking.
//
// The camera and the lights are not its business: they live in the uniform buffers of
// SharedUniforms, which every program reads. What it sets is per draw: the model matrix and
// the material, the program's own MaterialBlock buffer (render/MaterialBlock.h), uploaded in
// one piece and skipped when the material is the one it already holds.

#include <cstddef>
#include <optional>

#include <glm/mat4x4.hpp>

#include "gl/Buffer.h"
#include "gl/Program.h"
#include "gl/Texture.h"
#include "lighting/Evaluate.h"
#include "lighting/Material.h"
#include "render/Teaching.h"

namespace shadelab::render {

class ShaderSources;

class LightingProgram {
public:
    // Throws gl::ShaderError naming the stage, file and line on a compile or link error.
    LightingProgram(const ShaderSources& sources, lighting::ModelId model,
                    lighting::Shading shading, ShaderVariant variant = {});

    lighting::ModelId model() const { return model_; }
    lighting::Shading shading() const { return shading_; }

    void use();
    void setOutputSrgb(bool srgb);
    void setDisplayTransform(const lighting::DisplayTransform& transform);
    void setModelMatrix(const glm::mat4& model);
    void setMaterial(const lighting::Material& material);
    // Textured programs only: binds `texture` to the program's own unit, and the uv scale.
    void setTexture(const gl::Texture& texture, const glm::vec2& uvScale);
    bool isTextured() const { return textured_; }
    // Programs with maps (ShaderVariant::maps): binds one map's texture to its unit
    // (render/SurfaceMaps.h, mapUnit), and the uv scale that the texture and maps share.
    void bindMap(GLuint unit, const gl::Texture& texture);
    void setUvScale(const glm::vec2& uvScale);
    // Programs lit by the sky (ShaderVariant::environment): the environment light's intensity,
    // and the cube of the material's own lobe where it has one (EnvironmentMaps::exactLobeOf).
    // The shared maps are bound to their units once a frame (render/EnvironmentMaps.h).
    void setEnvironment(float intensity, const gl::Texture* exactLobe);

    // The unit a textured program samples its surface texture from (set once, after linking).
    static constexpr GLuint textureUnit = 0;

    // glUniform calls and material block uploads so far (FrameStats counts them per frame).
    std::size_t uniformUploads() const { return uniformUploads_; }

private:
    template <typename T> void upload(GLint location, const T& value) {
        gl::Program::set(location, value);
        ++uniformUploads_;
    }

    gl::Program program_;
    lighting::ModelId model_;
    lighting::Shading shading_;
    bool textured_;

    GLint modelMatrix_, normalMatrix_, srgb_, uvScale_;
    GLint exposureEv_, toneMap_;
    gl::Buffer materialBlock_;
    GLint environmentIntensity_ = -1, environmentUsesExact_ = -1;
    std::optional<float> currentEnvironmentIntensity_;
    std::optional<bool> currentUsesExact_;
    void bindEnvironmentSamplers();

    std::optional<bool> currentSrgb_;
    std::optional<lighting::DisplayTransform> currentTransform_;
    std::optional<lighting::Material> currentMaterial_;
    std::size_t uniformUploads_ = 0;
};

} // namespace shadelab::render
