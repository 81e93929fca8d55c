// SPDX-License-Identifier: MIT
#pragma once
// The shadow maps of one scene: a depth pass per map, into the layers of one depth array
// texture, and the Shadows uniform block that the SHADOWS programs read.
//
// A map is drawn again only when something it shows changed: a caster moved (or was added,
// removed or given another mesh), its light moved, its fitted view changed (a directional
// map is fitted to the casters, never to the camera; a spot's or a point light's to its
// light), or the map settings changed. So a steady frame, and a frame whose camera alone
// moved, costs no shadow pass at all (the flashlight's map aside, which the camera carries). The
// light set's Observer would say when a light moved; comparing the fitted views says it too, and
// also catches a casting object that moved.

#include <memory>
#include <optional>
#include <vector>

#include "gl/Buffer.h"
#include "gl/DepthLayers.h"
#include "gl/Program.h"
#include "render/MeshCache.h"
#include "render/ShaderSources.h"
#include "render/ShadowBlock.h"
#include "render/ShadowLayout.h"
#include "render/TextureCache.h"
#include "scene/Frame.h"
#include "scene/Scene.h"

namespace shadelab::render {

// The bias of one kind of light: the normal offset (in texels, times max(1, PCF radius)) and
// glPolygonOffset's slope factor and constant units for its depth pass.
struct ShadowBias {
    float normalOffsetTexels = 1.0f;
    float slopeFactor = 1.5f;
    float constantUnits = 2.0f;
    bool operator==(const ShadowBias&) const = default;
};

// Every choice of the shadow pass that `shadelab pitfalls` turns into a mistake.
struct ShadowTuning {
    ShadowBias directional{1.5f, 1.5f, 2.0f};
    ShadowBias spot{1.0f, 1.5f, 2.0f};
    ShadowBias point{1.5f, 1.5f, 2.0f};
    bool snapToTexels = true; // off: the sun's map swims as the camera moves
    // Teaching only (the swimming pitfall): the sun's map window is fitted this far (world
    // units) from where it belongs, so two frames differ in the map's fitting alone.
    glm::vec3 fittingShift{0.0f};
    bool operator==(const ShadowTuning&) const = default;
};

class ShadowPass {
public:
    ShadowPass() = default;

    // Draws the maps that need it for this frame and uploads the block. Returns false,
    // drawing nothing, when no light that is switched on casts shadows.
    // A caster whose alphaMode is mask casts only where it is not cut out (its colour texture
    // from `textures`; docs/lighting.md, "Transparency").
    bool update(const scene::Scene& scene, const scene::Frame& frame, const ShaderSources& sources,
                MeshCache& meshes, TextureCache& textures);
    // The maps to their unit and the block to its binding, for the lighting programs.
    void bind() const;

    void setTuning(const ShadowTuning& tuning) { tuning_ = tuning; }
    // The next update() draws every map, changed or not (the bench times the pass with it).
    void invalidate() {
        casters_.clear();
        slots_.clear();
    }
    const ShadowTuning& tuning() const { return tuning_; }
    // Every PCF map read with one bilinear comparison instead of the scene's radius: the
    // viewer's cheaper moving frames (viewer/RestingDetail.h). Only the block changes; no map
    // is drawn again for it.
    void setOneTapFilter(bool on) { oneTap_ = on; }

    // What the lighting programs are compiled for after the last update() that returned true.
    const ShadowLayout& layout() const { return layout_; }

    // Map layers drawn by the last update(), and in all.
    std::size_t layersDrawnLastUpdate() const { return lastLayers_; }
    std::size_t layersDrawn() const { return totalLayers_; }

private:
    struct Caster {
        const geometry::MeshData* mesh;
        glm::mat4 model;
        // A mask's cut-out: its texture's image, opacity and cutoff (null: casts wholly).
        const void* maskImage = nullptr;
        float opacity = 1.0f, cutoff = 0.0f;
        bool operator==(const Caster&) const = default;
    };
    // The depth program for masked casters, made when the first one is drawn.
    void useMaskProgram(const ShaderSources& sources);
    const ShadowBias& biasFor(scene::LightType type) const;
    void drawLayer(const ShadowView& view, const scene::Scene& scene,
                   const std::vector<glm::mat4>& world, const std::vector<BoundingSphere>& bounds,
                   MeshCache& meshes, TextureCache& textures, const ShaderSources& sources);

    std::optional<gl::Program> depthProgram_;
    GLint lightMatrix_ = -1;
    std::optional<gl::Program> maskProgram_;
    GLint maskLightMatrix_ = -1, maskUvScale_ = -1, maskOpacity_ = -1, maskCutoff_ = -1;
    std::optional<gl::DepthLayers> maps_;
    std::optional<gl::Buffer> block_;
    std::vector<Caster> casters_;   // what the maps show now
    std::vector<ShadowSlot> slots_; // what each map shows now
    std::optional<ShadowsBlock> uploaded_;
    ShadowTuning tuning_;
    ShadowTuning drawnTuning_;
    bool oneTap_ = false;
    ShadowLayout layout_;
    std::size_t lastLayers_ = 0;
    std::size_t totalLayers_ = 0;
};

} // namespace shadelab::render
