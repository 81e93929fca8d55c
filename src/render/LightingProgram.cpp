// SPDX-License-Identifier: MIT
#include "render/LightingProgram.h"

#include <memory>
#include <string>
#include <vector>

#include "gl/Capabilities.h"
#include "lighting/Registry.h"
#include "render/EnvironmentMaps.h"
#include "render/MaterialBlock.h"
#include "render/ModelFileInline.h"
#include "render/ModelFileProgram.h"
#include "render/ShaderComposer.h"
#include "render/SharedUniforms.h"
#include "render/SurfaceMaps.h"
#include "scene/Transform.h"

namespace shadelab::render {
namespace {

gl::Program link(const ShaderSources& sources, lighting::ModelId model, lighting::Shading shading,
                 ShaderVariant variant, const lighting::ModelFile* file) {
    std::vector<std::unique_ptr<gl::Shader>> shaders;
    std::vector<ComposedSource> composed;
    for (GLenum stage : stagesFor(shading)) {
        composed.push_back(composeStage(sources, model, shading, stage, variant, file));
    }
    if (file != nullptr) {
        std::vector<std::string> texts;
        for (const ComposedSource& c : composed) {
            texts.push_back(c.text);
        }
        checkModelFileNames(*file, texts);
    }
    const std::vector<GLenum> stages = stagesFor(shading);
    const bool separate = gl::capabilities().separateShaderUnits;
    for (std::size_t i = 0; i < stages.size(); ++i) {
        try {
            shaders.push_back(
                std::make_unique<gl::Shader>(stages[i], composed[i].text, composed[i].sourceNames));
        } catch (const gl::ShaderError& e) {
            if (file != nullptr && !separate) {
                throwInlinedModelFileError(*file, e); // the unit is in the stage's source
            }
            throw;
        }
        if (file != nullptr && separate) {
            // The file's unit beside each stage: each stage's lighting.glsl may call it.
            shaders.push_back(compileModelFileUnit(*file, stages[i]));
        }
    }
    const std::string label =
        (file != nullptr ? file->fileName : std::string(lighting::model(model).name)) + "/" +
        std::string(lighting::shadingName(shading));
    std::vector<const gl::Shader*> attached;
    for (const auto& shader : shaders) {
        attached.push_back(shader.get());
    }
    try {
        return gl::Program(attached, label);
    } catch (const gl::ShaderError& e) {
        if (file != nullptr) {
            throwModelFileLinkError(*file, e);
        }
        throw;
    }
}

} // namespace

LightingProgram::LightingProgram(const ShaderSources& sources, lighting::ModelId model,
                                 lighting::Shading shading, ShaderVariant variant,
                                 std::shared_ptr<const lighting::ModelFile> file)
    : program_(link(sources, model, shading, variant, file.get())), model_(model),
      shading_(shading), textured_(variant.textured) {
    const auto at = [this](const std::string& name) { return program_.uniformLocation(name); };
    modelMatrix_ = at("uModel");
    normalMatrix_ = at("uNormalMatrix");
    srgb_ = at("uSrgb");
    uvScale_ = at("uUvScale");
    exposureEv_ = at("uExposureEv");
    toneMap_ = at("uToneMap");
    SharedUniforms::connect(program_.id());
    if (file) {
        fileUniforms_ = ModelFileUniforms(program_, *file);
        file_ = std::move(file);
    }
    if (textured_) {
        // The sampler's unit is the program's own business, fixed once like its attributes.
        program_.use();
        gl::Program::set(at("uTexture"), static_cast<int>(textureUnit));
    }
    // Each map's sampler reads its own unit; a map the shading mode leaves out has no uniform.
    const std::pair<const char*, GLuint> mapSamplers[] = {{"uNormalMap", mapUnit::normal},
                                                          {"uSpecularMap", mapUnit::specular},
                                                          {"uRoughnessMap", mapUnit::roughness},
                                                          {"uOcclusionMap", mapUnit::occlusion},
                                                          {"uEmissiveMap", mapUnit::emissive}};
    if (variant.maps != 0) {
        program_.use();
        for (const auto& [name, unit] : mapSamplers) {
            if (const GLint location = at(name); location >= 0) {
                gl::Program::set(location, static_cast<int>(unit));
            }
        }
    }
    if (variant.environment) {
        bindEnvironmentSamplers();
    }
}

void LightingProgram::bindEnvironmentSamplers() {
    const auto at = [this](const std::string& name) { return program_.uniformLocation(name); };
    environmentIntensity_ = at("uEnvironmentIntensity");
    environmentUsesExact_ = at("uEnvironmentUsesExact");
    const std::pair<const char*, GLuint> samplers[] = {
        {"uEnvironmentIrradiance", environmentUnit::irradiance},
        {"uEnvironmentBrdf", environmentUnit::brdf},
        {"uEnvironmentSpecular", environmentUnit::specularLobe}};
    program_.use();
    for (const auto& [name, unit] : samplers) {
        if (const GLint location = at(name); location >= 0) {
            gl::Program::set(location, static_cast<int>(unit));
        }
    }
    // The maps' shape is fixed (EnvironmentMaps), so it is set once, like the units.
    gl::Program::set(at("uEnvironmentMaxLevel"), static_cast<float>(EnvironmentMaps::levels - 1));
    gl::Program::set(at("uEnvironmentBrdfSize"), static_cast<float>(EnvironmentMaps::brdfSide));
}

void LightingProgram::setEnvironment(float intensity, const gl::Texture& specularLobe,
                                     bool usesExact) {
    if (environmentIntensity_ >= 0 && currentEnvironmentIntensity_ != intensity) {
        upload(environmentIntensity_, intensity);
        currentEnvironmentIntensity_ = intensity;
    }
    // The unit is shared by every program, so it is bound for each draw.
    specularLobe.bind(environmentUnit::specularLobe);
    if (environmentUsesExact_ >= 0 && currentUsesExact_ != usesExact) {
        upload(environmentUsesExact_, usesExact ? 1 : 0);
        currentUsesExact_ = usesExact;
    }
}

void LightingProgram::use() {
    program_.use();
}

void LightingProgram::setOutputSrgb(bool srgb) {
    if (currentSrgb_ != srgb) {
        upload(srgb_, srgb ? 1 : 0);
        currentSrgb_ = srgb;
    }
}

void LightingProgram::setDisplayTransform(const lighting::DisplayTransform& transform) {
    if (currentTransform_ != transform) {
        upload(exposureEv_, static_cast<float>(transform.exposureEv));
        upload(toneMap_, static_cast<int>(transform.toneMap));
        currentTransform_ = transform;
    }
}

void LightingProgram::setModelMatrix(const glm::mat4& model) {
    upload(modelMatrix_, model);
    upload(normalMatrix_, scene::normalMatrix(model));
}

void LightingProgram::setModelFileValues(const lighting::Material& m, std::uint64_t version) {
    // Versions are unique in the process (scene/MaterialTable.h): an equal one is equal values.
    if (!file_ || currentFileValues_ == version) {
        return;
    }
    currentFileValues_ = version;
    uniformUploads_ += fileUniforms_.upload(m);
}

void LightingProgram::setTexture(const gl::Texture& texture, const glm::vec2& uvScale) {
    texture.bind(textureUnit);
    upload(uvScale_, uvScale);
}

void LightingProgram::bindMap(GLuint unit, const gl::Texture& texture) {
    texture.bind(unit);
}

void LightingProgram::setUvScale(const glm::vec2& uvScale) {
    upload(uvScale_, uvScale);
}

} // namespace shadelab::render
