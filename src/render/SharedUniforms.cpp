// SPDX-License-Identifier: MIT
#include "render/SharedUniforms.h"

#include "render/ShadowBlock.h"

#include <stdexcept>
#include <string>

#include "render/MaterialBlock.h"

namespace shadelab::render {
namespace {

void connectBlock(GLuint program, const char* name, GLuint binding, std::size_t expectedSize) {
    const GLuint index = glGetUniformBlockIndex(program, name);
    if (index == GL_INVALID_INDEX) {
        return;
    }
    GLint size = 0;
    glGetActiveUniformBlockiv(program, index, GL_UNIFORM_BLOCK_DATA_SIZE, &size);
    // Mesa counts std140's padding of the block to a multiple of 16 bytes, ANGLE (the
    // browser) stops at the last member; both are the same layout.
    const std::size_t padded = (static_cast<std::size_t>(size) + 15) / 16 * 16;
    if (padded != expectedSize) {
        throw std::logic_error(std::string("uniform block ") + name + " is " +
                               std::to_string(size) + " bytes in GLSL but " +
                               std::to_string(expectedSize) +
                               " in render/UniformBlocks.h or render/MaterialBlock.h");
    }
    glUniformBlockBinding(program, index, binding);
}

} // namespace

SharedUniforms::SharedUniforms()
    : camera_(GL_UNIFORM_BUFFER, nullptr, sizeof(CameraBlock), GL_DYNAMIC_DRAW),
      lights_(GL_UNIFORM_BUFFER, nullptr, sizeof(LightsBlock), GL_DYNAMIC_DRAW) {}

void SharedUniforms::observe(const scene::Camera& camera, const scene::LightSet& lights) {
    if (observedCamera_ != &camera || !cameraSubscription_.isActive()) {
        cameraSubscription_ =
            camera.subscribe([this](const scene::CameraState&) { cameraStale_ = true; });
        observedCamera_ = &camera;
    }
    if (observedLights_ != &lights || !lightsSubscription_.isActive()) {
        lightsSubscription_ =
            lights.subscribe([this](const scene::LightsState&) { lightsStale_ = true; });
        observedLights_ = &lights;
    }
}

void SharedUniforms::bind(const scene::Frame& frame) {
    if (cameraStale_ || frame.aspectRatio != uploadedAspect_) {
        const CameraBlock block = packCamera(frame.camera);
        camera_.update(&block, sizeof(block));
        cameraStale_ = false;
        uploadedAspect_ = frame.aspectRatio;
        ++cameraUploads_;
    }
    if (frame.hasAttachedLights && frame.lights.lights != uploadedLights_) {
        lightsStale_ = true; // a carrier moved its light
    }
    if (lightsStale_) {
        const LightsBlock block = packLights(frame.lights);
        lights_.update(&block, sizeof(block));
        lightsStale_ = false;
        ++lightUploads_;
        uploadedLights_ =
            frame.hasAttachedLights ? frame.lights.lights : std::vector<scene::Light>{};
    }
    glBindBufferBase(GL_UNIFORM_BUFFER, cameraBlockBinding, camera_.id());
    glBindBufferBase(GL_UNIFORM_BUFFER, lightsBlockBinding, lights_.id());
}

void SharedUniforms::connect(GLuint program) {
    connectBlock(program, "Camera", cameraBlockBinding, sizeof(CameraBlock));
    connectBlock(program, "Lights", lightsBlockBinding, sizeof(LightsBlock));
    connectBlock(program, "MaterialBlock", materialBlockBinding, materialBlockLayout().sizeInBytes);
    // The SHADOWS variant's block and maps (render/ShadowPass.h); other programs have neither.
    connectBlock(program, "Shadows", shadowsBlockBinding, sizeof(ShadowsBlock));
    const GLint maps = glGetUniformLocation(program, "uShadowMaps");
    if (maps >= 0) {
        GLint current = 0;
        glGetIntegerv(GL_CURRENT_PROGRAM, &current);
        glUseProgram(program);
        glUniform1i(maps, shadowTextureUnit);
        glUseProgram(static_cast<GLuint>(current));
    }
}

} // namespace shadelab::render
