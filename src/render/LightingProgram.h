#pragma once
// One linked program for one model x shading pair, with typed setters over uniform locations
// that are looked up once, after linking.
//
// It observes a camera and a light set (Observer): a notification only records the new value;
// the upload happens once, when the program is next used. So a frame with no change uploads
// nothing, and a camera move uploads once per program that draws.

#include <array>
#include <cstddef>
#include <optional>

#include <glm/mat4x4.hpp>

#include "gl/Program.h"
#include "gl/Texture.h"
#include "lighting/Evaluate.h"
#include "lighting/Material.h"
#include "render/Teaching.h"
#include "scene/Camera.h"
#include "scene/Lights.h"

namespace shadelab::render {

class ShaderSources;

class LightingProgram {
public:
    // Throws gl::ShaderError naming the stage, file and line on a compile or link error.
    LightingProgram(const ShaderSources& sources, lighting::ModelId model,
                    lighting::Shading shading, ShaderVariant variant = {});

    lighting::ModelId model() const { return model_; }
    lighting::Shading shading() const { return shading_; }

    // Starts observing these subjects; a no-op when already observing exactly them.
    void observe(scene::Camera& camera, scene::LightSet& lights);

    // glUseProgram, then any pending camera or light upload.
    void use();
    void setOutputSrgb(bool srgb);
    void setDisplayTransform(const lighting::DisplayTransform& transform);
    void setModelMatrix(const glm::mat4& model);
    void setMaterial(const lighting::Material& material);
    // Textured programs only: binds `texture` to the program's own unit, and the uv scale.
    void setTexture(const gl::Texture& texture, const glm::vec2& uvScale);
    bool isTextured() const { return textured_; }

    // The unit a textured program samples its surface texture from (set once, after linking).
    static constexpr GLuint textureUnit = 0;

    // How many times camera / light data went to the GPU (for tests of the Observer).
    std::size_t cameraUploads() const { return cameraUploads_; }
    std::size_t lightUploads() const { return lightUploads_; }

private:
    struct MaterialLocations {
        GLint ra, rd, rs, h, roughness, f0, distribution, smoothness, metalness, transparency,
            alphaX, alphaY, nu, nv;
    };
    struct LightLocations {
        GLint type, position, direction, color, attenuation, cosInner, cosOuter;
    };

    void uploadCamera(const scene::CameraState& state);
    void uploadLights(const scene::LightsState& state);

    gl::Program program_;
    lighting::ModelId model_;
    lighting::Shading shading_;
    bool textured_;

    GLint modelMatrix_, normalMatrix_, view_, projection_, eye_, ambient_, lightCount_, srgb_,
        uvScale_;
    GLint exposureEv_, toneMap_;
    MaterialLocations material_{};
    std::array<LightLocations, scene::maxLights> lights_{};

    scene::Subscription cameraSubscription_;
    scene::Subscription lightsSubscription_;
    const scene::Camera* observedCamera_ = nullptr;
    const scene::LightSet* observedLights_ = nullptr;
    std::optional<scene::CameraState> pendingCamera_;
    std::optional<scene::LightsState> pendingLights_;
    std::optional<bool> currentSrgb_;
    std::optional<lighting::DisplayTransform> currentTransform_;
    std::size_t cameraUploads_ = 0;
    std::size_t lightUploads_ = 0;
};

} // namespace shadelab::render
