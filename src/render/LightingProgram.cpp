#include "render/LightingProgram.h"

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <glm/trigonometric.hpp>

#include "lighting/Registry.h"
#include "render/ShaderComposer.h"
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

// LIGHT_POINT, LIGHT_DIRECTIONAL and LIGHT_SPOT of lighting.glsl. A flashlight is a spot
// whose position and direction the light set already took from the camera.
int glslLightType(scene::LightType type) {
    switch (type) {
    case scene::LightType::Point:
        return 0;
    case scene::LightType::Directional:
        return 1;
    case scene::LightType::Spot:
    case scene::LightType::Flashlight:
        return 2;
    }
    return 0;
}

} // namespace

LightingProgram::LightingProgram(const ShaderSources& sources, lighting::ModelId model,
                                 lighting::Shading shading, ShaderVariant variant)
    : program_(link(sources, model, shading, variant)), model_(model), shading_(shading),
      textured_(variant.textured) {
    const auto at = [this](const std::string& name) { return program_.uniformLocation(name); };
    modelMatrix_ = at("uModel");
    normalMatrix_ = at("uNormalMatrix");
    view_ = at("uView");
    projection_ = at("uProjection");
    eye_ = at("uEye");
    ambient_ = at("uAmbient");
    lightCount_ = at("uLightCount");
    srgb_ = at("uSrgb");
    uvScale_ = at("uUvScale");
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
    for (std::size_t i = 0; i < lights_.size(); ++i) {
        const std::string index = "[" + std::to_string(i) + "]";
        lights_[i] = {at("uLightType" + index),        at("uLightPosition" + index),
                      at("uLightDirection" + index),   at("uLightColor" + index),
                      at("uLightAttenuation" + index), at("uLightCosInner" + index),
                      at("uLightCosOuter" + index)};
    }
}

void LightingProgram::observe(scene::Camera& camera, scene::LightSet& lights) {
    if (observedCamera_ != &camera || !cameraSubscription_.isActive()) {
        cameraSubscription_ =
            camera.subscribe([this](const scene::CameraState& state) { pendingCamera_ = state; });
        observedCamera_ = &camera;
    }
    if (observedLights_ != &lights || !lightsSubscription_.isActive()) {
        lightsSubscription_ =
            lights.subscribe([this](const scene::LightsState& state) { pendingLights_ = state; });
        observedLights_ = &lights;
    }
}

void LightingProgram::use() {
    program_.use();
    if (pendingCamera_) {
        uploadCamera(*pendingCamera_);
        pendingCamera_.reset();
    }
    if (pendingLights_) {
        uploadLights(*pendingLights_);
        pendingLights_.reset();
    }
}

void LightingProgram::uploadCamera(const scene::CameraState& state) {
    gl::Program::set(view_, state.view);
    gl::Program::set(projection_, state.projection);
    gl::Program::set(eye_, state.eye);
    ++cameraUploads_;
}

void LightingProgram::uploadLights(const scene::LightsState& state) {
    gl::Program::set(ambient_, state.ambient);
    // Lights that are switched off are not sent at all, so the shader loops over lit ones.
    std::size_t count = 0;
    for (const scene::Light& light : state.lights) {
        if (!light.enabled || count == lights_.size()) {
            continue;
        }
        const LightLocations& at = lights_[count++];
        gl::Program::set(at.type, glslLightType(light.type));
        gl::Program::set(at.position, light.position);
        gl::Program::set(at.direction, light.direction);
        gl::Program::set(at.color, light.color);
        gl::Program::set(at.attenuation, light.attenuation);
        gl::Program::set(at.cosInner, std::cos(glm::radians(light.innerDegrees)));
        gl::Program::set(at.cosOuter, std::cos(glm::radians(light.outerDegrees)));
    }
    gl::Program::set(lightCount_, static_cast<int>(count));
    ++lightUploads_;
}

void LightingProgram::setOutputSrgb(bool srgb) {
    if (currentSrgb_ != srgb) {
        gl::Program::set(srgb_, srgb ? 1 : 0);
        currentSrgb_ = srgb;
    }
}

void LightingProgram::setModelMatrix(const glm::mat4& model) {
    gl::Program::set(modelMatrix_, model);
    gl::Program::set(normalMatrix_, scene::normalMatrix(model));
}

void LightingProgram::setMaterial(const lighting::Material& m) {
    gl::Program::set(material_.ra, m.ra);
    gl::Program::set(material_.rd, m.rd);
    gl::Program::set(material_.rs, m.rs);
    gl::Program::set(material_.h, m.h);
    gl::Program::set(material_.roughness, m.roughness);
    gl::Program::set(material_.f0, m.f0);
    gl::Program::set(material_.distribution, m.distribution == lighting::Distribution::Ggx ? 1 : 0);
    gl::Program::set(material_.smoothness, m.smoothness);
    gl::Program::set(material_.metalness, m.metalness);
    gl::Program::set(material_.transparency, m.transparency);
    gl::Program::set(material_.alphaX, m.alphaX);
    gl::Program::set(material_.alphaY, m.alphaY);
    gl::Program::set(material_.nu, m.nu);
    gl::Program::set(material_.nv, m.nv);
}

void LightingProgram::setTexture(const gl::Texture& texture, const glm::vec2& uvScale) {
    texture.bind(textureUnit);
    gl::Program::set(uvScale_, uvScale);
}

} // namespace shadelab::render
