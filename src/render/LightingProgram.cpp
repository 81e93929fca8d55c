#include "render/LightingProgram.h"

#include <memory>
#include <string>
#include <vector>

#include "lighting/Registry.h"
#include "render/ShaderComposer.h"
#include "render/SharedUniforms.h"
#include "scene/Transform.h"

namespace shadelab::render {
namespace {

gl::Program link(const ShaderSources& sources, lighting::ModelId model, lighting::Shading shading,
                 ShaderVariant variant) {
    std::vector<std::unique_ptr<gl::Shader>> shaders;
    for (GLenum stage : stagesFor(shading)) {
        ComposedSource source = composeStage(sources, model, shading, stage, variant);
        shaders.push_back(std::make_unique<gl::Shader>(stage, source.text, source.sourceNames));
    }
    const std::string label = std::string(lighting::model(model).name) + "/" +
                              std::string(lighting::shadingName(shading));
    if (shaders.size() == 3) {
        return gl::Program({shaders[0].get(), shaders[1].get(), shaders[2].get()}, label);
    }
    return gl::Program({shaders[0].get(), shaders[1].get()}, label);
}

} // namespace

LightingProgram::LightingProgram(const ShaderSources& sources, lighting::ModelId model,
                                 lighting::Shading shading, ShaderVariant variant)
    : program_(link(sources, model, shading, variant)), model_(model), shading_(shading),
      textured_(variant.textured) {
    const auto at = [this](const std::string& name) { return program_.uniformLocation(name); };
    modelMatrix_ = at("uModel");
    normalMatrix_ = at("uNormalMatrix");
    srgb_ = at("uSrgb");
    uvScale_ = at("uUvScale");
    exposureEv_ = at("uExposureEv");
    toneMap_ = at("uToneMap");
    SharedUniforms::connect(program_.id());
    if (textured_) {
        // The sampler's unit is the program's own business, fixed once like its attributes.
        program_.use();
        gl::Program::set(at("uTexture"), static_cast<int>(textureUnit));
    }
    material_ = {at("uMaterial.ra"),           at("uMaterial.rd"),
                 at("uMaterial.rs"),           at("uMaterial.h"),
                 at("uMaterial.roughness"),    at("uMaterial.f0"),
                 at("uMaterial.distribution"), at("uMaterial.smoothness"),
                 at("uMaterial.metalness"),    at("uMaterial.transparency"),
                 at("uMaterial.alphaX"),       at("uMaterial.alphaY"),
                 at("uMaterial.nu"),           at("uMaterial.nv")};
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
        gl::Program::set(exposureEv_, static_cast<float>(transform.exposureEv));
        gl::Program::set(toneMap_, static_cast<int>(transform.toneMap));
        currentTransform_ = transform;
    }
}

void LightingProgram::setModelMatrix(const glm::mat4& model) {
    upload(modelMatrix_, model);
    upload(normalMatrix_, scene::normalMatrix(model));
}

void LightingProgram::setMaterial(const lighting::Material& m) {
    // Sorted draws give a program runs of one material; only the first of a run uploads.
    if (currentMaterial_ == m) {
        return;
    }
    currentMaterial_ = m;
    upload(material_.ra, m.ra);
    upload(material_.rd, m.rd);
    upload(material_.rs, m.rs);
    upload(material_.h, m.h);
    upload(material_.roughness, m.roughness);
    upload(material_.f0, m.f0);
    upload(material_.distribution, m.distribution == lighting::Distribution::Ggx ? 1 : 0);
    upload(material_.smoothness, m.smoothness);
    upload(material_.metalness, m.metalness);
    upload(material_.transparency, m.transparency);
    upload(material_.alphaX, m.alphaX);
    upload(material_.alphaY, m.alphaY);
    upload(material_.nu, m.nu);
    upload(material_.nv, m.nv);
}

void LightingProgram::setTexture(const gl::Texture& texture, const glm::vec2& uvScale) {
    texture.bind(textureUnit);
    upload(uvScale_, uvScale);
}

} // namespace shadelab::render
