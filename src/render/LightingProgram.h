// SPDX-License-Identifier: MIT
#pragma once
// One linked program for one model x shading pair, with typed setters over uniform locations
// that are looked up once, after linking.
//
// The camera and the lights are not its business: they live in the uniform buffers of
// SharedUniforms, which every program reads, and so is the material: each has a MaterialBlock
// buffer of its own (render/MaterialBuffers.h), bound before the draw. What a program sets is
// per draw: the model matrix and, for a model file's program, the file's parameter values.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>

#include <glm/mat4x4.hpp>

#include "gl/Program.h"
#include "gl/Texture.h"
#include "lighting/Evaluate.h"
#include "lighting/Material.h"
#include "render/ModelFileProgram.h"
#include "render/Teaching.h"

namespace shadelab::render {

class ShaderSources;

class LightingProgram {
public:
    // Throws gl::ShaderError naming the stage, file and line on a compile or link error.
    // With `file`, the model is the file's (render/ModelFileProgram.h): a mistake in it throws
    // lighting::ModelFileError, located in the file.
    LightingProgram(const ShaderSources& sources, lighting::ModelId model,
                    lighting::Shading shading, ShaderVariant variant = {},
                    std::shared_ptr<const lighting::ModelFile> file = nullptr);

    lighting::ModelId model() const { return model_; }
    lighting::Shading shading() const { return shading_; }
    const lighting::ModelFile* modelFile() const { return file_.get(); }

    void use();
    void setOutputSrgb(bool srgb);
    void setDisplayTransform(const lighting::DisplayTransform& transform);
    void setModelMatrix(const glm::mat4& model);
    // A model file's program: the file's parameter values of `material`, uploaded unless the
    // values of that version (MaterialTable::version) are the ones it holds.
    void setModelFileValues(const lighting::Material& material, std::uint64_t version);
    // Textured programs only: binds `texture` to the program's own unit, and the uv scale.
    void setTexture(const gl::Texture& texture, const glm::vec2& uvScale);
    bool isTextured() const { return textured_; }
    // Programs with maps (ShaderVariant::maps): binds one map's texture to its unit
    // (render/SurfaceMaps.h, mapUnit), and the uv scale that the texture and maps share.
    void bindMap(GLuint unit, const gl::Texture& texture);
    void setUvScale(const glm::vec2& uvScale);
    // Programs lit by the sky (ShaderVariant::environment): the environment light's intensity,
    // and the cube its specular lobe reads (EnvironmentMaps::specularCubeOf), `usesExact` where
    // that is the cube of the material's own lobe.
    // The shared maps are bound to their units once a frame (render/EnvironmentMaps.h).
    void setEnvironment(float intensity, const gl::Texture& specularLobe, bool usesExact);

    // The unit a textured program samples its surface texture from (set once, after linking).
    static constexpr GLuint textureUnit = 0;

    // glUniform calls so far (FrameStats counts them per frame).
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
    GLint environmentIntensity_ = -1, environmentUsesExact_ = -1;
    std::optional<float> currentEnvironmentIntensity_;
    std::optional<bool> currentUsesExact_;
    void bindEnvironmentSamplers();

    std::optional<bool> currentSrgb_;
    std::optional<lighting::DisplayTransform> currentTransform_;
    std::uint64_t currentFileValues_ = 0; // the version whose file values are uploaded
    std::shared_ptr<const lighting::ModelFile> file_;
    ModelFileUniforms fileUniforms_;
    std::size_t uniformUploads_ = 0;
};

} // namespace shadelab::render
