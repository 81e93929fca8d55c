// SPDX-License-Identifier: MIT
#include "render/ShadowPass.h"

#include <cstring>

#include "gl/Shader.h"
#include "render/Pass.h"
#include "render/ShaderComposer.h"
#include "render/TextureCache.h"
#include "render/ViewFrustum.h"

namespace shadelab::render {

const ShadowBias& ShadowPass::biasFor(scene::LightType type) const {
    switch (type) {
    case scene::LightType::Directional:
        return tuning_.directional;
    case scene::LightType::Point:
        return tuning_.point;
    default:
        return tuning_.spot;
    }
}

bool ShadowPass::update(const scene::Scene& scene, const scene::Frame& frame,
                        const ShaderSources& sources, MeshCache& meshes, TextureCache& textures) {
    const std::vector<glm::mat4>& world = frame.world;
    lastLayers_ = 0;
    if (!scene.castsShadows()) {
        return false;
    }
    // The casters, and their world bounds for fitting and culling.
    std::vector<Caster> casters;
    std::vector<BoundingSphere> bounds(scene.objects.size());
    CasterBounds casterBounds;
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const scene::Object& object = scene.objects[i];
        if (!object.mesh || !object.castsShadows) {
            continue;
        }
        const scene::SurfaceMaterial& surface = scene.surfaceOf(object);
        const bool masked = surface.params.alphaMode == lighting::AlphaMode::Mask;
        casters.push_back({object.mesh.get(), world[i],
                           masked && surface.texture ? surface.texture.texture.get() : nullptr,
                           masked ? surface.params.opacity : 1.0f,
                           masked ? surface.params.alphaCutoff : 0.0f});
        bounds[i] = transformSphere(meshes.bounds(object.mesh), world[i]);
        casterBounds.push_back(bounds[i]);
    }
    // The slots: each enabled shadow-casting light with its fitted views.
    std::vector<ShadowSlot> slots;
    int lightIndex = 0, layers = 0;
    for (const scene::Light& light : frame.lights.lights) {
        if (!light.enabled) {
            continue;
        }
        if (light.castsShadows && slots.size() < maxShadowLights) {
            ShadowSlot slot;
            slot.light = lightIndex;
            slot.firstLayer = layers;
            slot.views = fitShadowViews(light, casterBounds, scene.shadowMaps.size,
                                        tuning_.snapToTexels, tuning_.fittingShift);
            slot.position = light.position;
            slot.direction = light.direction;
            slot.type = light.type;
            slot.normalOffsetTexels = biasFor(light.type).normalOffsetTexels;
            layers += static_cast<int>(slot.views.size());
            slots.push_back(std::move(slot));
        }
        ++lightIndex;
    }
    const bool pcf = scene.shadowMaps.filter == scene::ShadowFilter::Pcf;
    bool redrawAll = casters != casters_ || tuning_ != drawnTuning_;
    if (!maps_ || maps_->size() != scene.shadowMaps.size || maps_->layers() < layers) {
        maps_.emplace(scene.shadowMaps.size, std::max(layers, 1), pcf);
        redrawAll = true;
    }
    maps_->setLinear(pcf);
    if (!depthProgram_) {
        const ComposedSource vs = composeShadowDepthStage(sources, GL_VERTEX_SHADER);
        const ComposedSource fs = composeShadowDepthStage(sources, GL_FRAGMENT_SHADER);
        const gl::Shader vertex(GL_VERTEX_SHADER, vs.text, vs.sourceNames);
        const gl::Shader fragment(GL_FRAGMENT_SHADER, fs.text, fs.sourceNames);
        depthProgram_.emplace(std::initializer_list<const gl::Shader*>{&vertex, &fragment},
                              "shadow depth");
        lightMatrix_ = depthProgram_->requiredUniform("uLightMatrix");
    }

    // Only the layers whose view or casters changed are drawn.
    depthProgram_->use();
    for (std::size_t s = 0; s < slots.size(); ++s) {
        const ShadowSlot& slot = slots[s];
        if (!redrawAll && s < slots_.size() && slots_[s].views == slot.views &&
            slots_[s].firstLayer == slot.firstLayer) {
            continue; // nothing it shows changed
        }
        // Both faces, so open meshes and planes cast too; the depth pushed back by the bias.
        const ShadowBias& bias = biasFor(slot.type);
        gl::RenderState state;
        state.offsetSlope = bias.slopeFactor;
        state.offsetUnits = bias.constantUnits;
        for (std::size_t v = 0; v < slot.views.size(); ++v) {
            const int layer = slot.firstLayer + static_cast<int>(v);
            const Pass pass([&] { maps_->bindLayer(layer); },
                            {.color = std::nullopt, .depth = true}, state);
            drawLayer(slot.views[v], scene, world, bounds, meshes, textures, sources);
            ++lastLayers_;
        }
    }
    totalLayers_ += lastLayers_;
    casters_ = std::move(casters);
    slots_ = slots;
    drawnTuning_ = tuning_;

    scene::ShadowMaps maps = scene.shadowMaps;
    if (oneTap_) {
        maps.radius = 0.0f; // one bilinear comparison (shaders/shadows.glsl); no map changes
    }
    const ShadowsBlock block = packShadows(slots, maps);
    layout_ = shadowLayoutOf(slots, maps);
    if (!block_) {
        block_.emplace(GL_UNIFORM_BUFFER, nullptr, sizeof(ShadowsBlock), GL_DYNAMIC_DRAW);
    }
    if (!uploaded_ || std::memcmp(&*uploaded_, &block, sizeof(block)) != 0) {
        block_->update(&block, sizeof(block)); // a steady frame uploads nothing
        uploaded_ = block;
    }
    return true;
}

void ShadowPass::drawLayer(const ShadowView& view, const scene::Scene& scene,
                           const std::vector<glm::mat4>& world,
                           const std::vector<BoundingSphere>& bounds, MeshCache& meshes,
                           TextureCache& textures, const ShaderSources& sources) {
    const ViewFrustum frustum(view.matrix);
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const scene::Object& object = scene.objects[i];
        if (!object.mesh || !object.castsShadows || !frustum.intersects(bounds[i])) {
            continue;
        }
        const scene::SurfaceMaterial& surface = scene.surfaceOf(object);
        const lighting::Material& m = surface.params;
        if (m.alphaMode == lighting::AlphaMode::Mask) {
            if (!surface.texture) {
                if (m.opacity < m.alphaCutoff) {
                    continue; // cut out everywhere: no shadow at all
                }
            } else {
                // Its cut-outs are discarded (shadow-depth.frag), then back to the plain program.
                useMaskProgram(sources);
                textures.surface(surface.texture).bind(0);
                gl::Program::set(maskUvScale_, surface.texture.uvScale);
                gl::Program::set(maskOpacity_, m.opacity);
                gl::Program::set(maskCutoff_, m.alphaCutoff);
                gl::Program::set(maskLightMatrix_, view.matrix * world[i]);
                meshes.of(object.mesh).draw();
                depthProgram_->use();
                continue;
            }
        }
        gl::Program::set(lightMatrix_, view.matrix * world[i]);
        meshes.of(object.mesh).draw();
    }
}

void ShadowPass::useMaskProgram(const ShaderSources& sources) {
    if (!maskProgram_) {
        const ComposedSource vs = composeShadowDepthStage(sources, GL_VERTEX_SHADER, true);
        const ComposedSource fs = composeShadowDepthStage(sources, GL_FRAGMENT_SHADER, true);
        const gl::Shader vertex(GL_VERTEX_SHADER, vs.text, vs.sourceNames);
        const gl::Shader fragment(GL_FRAGMENT_SHADER, fs.text, fs.sourceNames);
        maskProgram_.emplace(std::initializer_list<const gl::Shader*>{&vertex, &fragment},
                             "shadow depth of masks");
        maskLightMatrix_ = maskProgram_->requiredUniform("uLightMatrix");
        maskUvScale_ = maskProgram_->requiredUniform("uUvScale");
        maskOpacity_ = maskProgram_->requiredUniform("uOpacity");
        maskCutoff_ = maskProgram_->requiredUniform("uAlphaCutoff");
        maskProgram_->use();
        gl::Program::set(maskProgram_->requiredUniform("uTexture"), 0); // unit 0, set once
    }
    maskProgram_->use();
}

void ShadowPass::bind() const {
    if (maps_ && block_) {
        maps_->bindTexture(static_cast<GLuint>(shadowTextureUnit));
        glBindBufferBase(GL_UNIFORM_BUFFER, shadowsBlockBinding, block_->id());
    }
}

} // namespace shadelab::render
