// SPDX-License-Identifier: MIT
#pragma once
// The Renderer draws a Scene into a RenderTarget. PNG output, tests and the viewer all use it,
// so what the window shows is what the tests proved.

#include <memory>

#include "io/Image.h"
#include "render/DrawList.h"
#include "render/EnvironmentMaps.h"
#include "render/FrameContext.h"
#include "render/FrameStats.h"
#include "render/GpuMesh.h"
#include "render/InstanceBuffer.h"
#include "render/MaterialBuffers.h"
#include "render/MeshCache.h"
#include "render/Pass.h"
#include "render/ProgramLibrary.h"
#include "render/RenderTarget.h"
#include "render/RendererOptions.h"
#include "render/ShadowPass.h"
#include "render/SharedUniforms.h"
#include "render/SkyPass.h"
#include "render/Teaching.h"
#include "render/TextureCache.h"
#include "render/ViewFrustum.h"
#include "scene/Frame.h"
#include "scene/Scene.h"

namespace shadelab::render {

class Renderer {
public:
    // Needs a current GL context. Uses the GLSL compiled into the binary.
    Renderer();
    explicit Renderer(std::unique_ptr<ShaderSources> sources);

    // Draws one frame of `scene` at time t (for spin steps) into `target`. The scene is only
    // read: what the frame derives from it (the camera at the target's aspect ratio, so the
    // picture never deforms, the world matrices and the carried lights) is the frame object,
    // kept as lastFrame() for the passes drawn over the picture.
    void render(const scene::Scene& scene, RenderTarget& target, double timeSeconds = 0.0);
    const scene::Frame& lastFrame() const { return frame_; }

    void setOptions(const RendererOptions& options) { options_ = options; }
    const RendererOptions& options() const { return options_; }
    // What the last frame asked of GL.
    const FrameStats& lastFrameStats() const { return stats_; }
    // The camera and light buffers every program reads; their upload counts are the Observer's.
    const SharedUniforms& sharedUniforms() const { return shared_; }

    ProgramLibrary& programs() { return programs_; }
    // The GPU meshes, for the pick pass and the overlay to draw the same copies.
    const std::shared_ptr<MeshCache>& meshes() const { return meshes_; }

    // Teaching paths for `shadelab pitfalls` only; the default is no mistake at all.
    void setTeachingMistakes(const TeachingMistakes& mistakes) { mistakes_ = mistakes; }
    const TeachingMistakes& teachingMistakes() const { return mistakes_; }

    // The viewer's K key: the sky stops following the camera and shows as a cube.
    void setSkyAnchor(const SkyAnchor& anchor) { skyAnchor_ = anchor; }
    const SkyAnchor& skyAnchor() const { return skyAnchor_; }

    const TextureCache& textures() const { return textures_; }
    // The materials' uniform buffers (their upload count, for the tests).
    const MaterialBuffers& materialBuffers() const { return materials_; }

    // The shadow maps (render/ShadowPass.h): their tuning for the pitfalls, their counters.
    ShadowPass& shadowPass() { return shadows_; }
    // Whether the last frame drew with shadows (a light casts them and options().shadows).
    bool shadowsOn() const { return stats_.shadowed; }
    // The environment light's maps (their build count, for the bench and the tests).
    EnvironmentMaps& environmentMaps() { return environment_; }

private:
    // A world-space bounding sphere, recomputed only when the object's matrix or mesh changed.
    struct CachedBounds {
        const geometry::MeshData* mesh = nullptr;
        glm::mat4 model{0.0f};
        BoundingSphere world;
    };

    // The lobe `object` reads from a cube of its own (EnvironmentMaps::exactLobeOf), unless the
    // options ask every lobe to read the prefiltered levels.
    std::optional<EnvironmentLobe> exactLobeOf(const scene::SurfaceMaterial& surface) const;
    const GpuMesh& levelOfDetail(const scene::Object& object, const BoundingSphere& world,
                                 const FrameContext& f, int viewportHeight);
    // The program of a draw this frame: the object's model and shading, in the variant that
    // the rules, its texture, instancing and the shadows ask for.
    LightingProgram& programFor(const scene::Object& object, bool instanced, const FrameContext& f);
    // The opaque pass, the sky and the blended pass, each a Pass of its own (render/Pass.h).
    void drawOpaque(RenderTarget& target, const FrameContext& f, std::vector<DrawItem>& blended);
    void drawSky(RenderTarget& target, const FrameContext& f);
    // The course's way: every object in scene order, its program bound each time.
    // Blended objects are only collected, for drawBlended after the sky.
    void drawNaive(const FrameContext& f, std::vector<DrawItem>& blended);
    // The blended pass (render/Transparency.h): back to front, back faces then front faces.
    void drawBlended(RenderTarget& target, const std::vector<DrawItem>& blended,
                     const FrameContext& f);
    // The fast way, in two steps: the visible objects as draw items in the cheapest order,
    // then those items submitted, runs of equal ones as one instanced draw.
    std::vector<DrawItem> buildDrawList(const FrameContext& f, int viewportHeight);
    void submit(const std::vector<DrawItem>& items, const FrameContext& f, Pass& pass);
    // What every draw of `object` sets before it draws: output, display transform, material
    // (its buffer bound, uploaded only when its version changed) and texture.
    void setSurface(LightingProgram& program, const scene::Object& object, const FrameContext& f);
    // Draws items [first, end), which drawTogether() grouped, as one instanced draw.
    void drawInstanced(LightingProgram& program, const std::vector<DrawItem>& items,
                       std::size_t first, std::size_t end, const FrameContext& f);
    void drawObject(LightingProgram& program, const scene::Object& object, const glm::mat4& model,
                    const GpuMesh& mesh, const FrameContext& f);

    TeachingMistakes mistakes_;
    RendererOptions options_;
    // The last frame's results, kept for the passes drawn over the picture and the counters;
    // everything else a frame needs lives in its FrameContext.
    scene::Frame frame_;
    FrameStats stats_;
    ProgramLibrary programs_;
    SharedUniforms shared_;
    std::shared_ptr<MeshCache> meshes_ = std::make_shared<MeshCache>();
    std::vector<CachedBounds> bounds_; // by object index
    TextureCache textures_;
    MaterialBuffers materials_; // one MaterialBlock per material of the scene, by id
    SkyPass sky_;
    InstanceBuffer instances_;
    std::vector<InstanceData> instanceData_; // one run's matrices, reused frame to frame
    SkyAnchor skyAnchor_;
    ShadowPass shadows_;
    EnvironmentMaps environment_;
};

// Renders into a new offscreen framebuffer of `size` (MSAA with samples > 1) and reads it back.
io::Image renderOffscreen(Renderer& renderer, const scene::Scene& scene, scene::ImageSize size,
                          double timeSeconds = 0.0, int samples = 1);

} // namespace shadelab::render
