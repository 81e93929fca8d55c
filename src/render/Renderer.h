#pragma once
// The Renderer draws a Scene into a RenderTarget. PNG output, tests and the viewer all use it,
// so what the window shows is what the tests proved.

#include <map>
#include <memory>

#include "io/Image.h"
#include "render/DrawList.h"
#include "render/FrameStats.h"
#include "render/GpuMesh.h"
#include "render/InstanceBuffer.h"
#include "render/ProgramLibrary.h"
#include "render/RenderTarget.h"
#include "render/RendererOptions.h"
#include "render/ShadowPass.h"
#include "render/SharedUniforms.h"
#include "render/SkyPass.h"
#include "render/Teaching.h"
#include "render/TextureCache.h"
#include "render/ViewFrustum.h"
#include "scene/Scene.h"

namespace shadelab::render {

class Renderer {
public:
    // Needs a current GL context. Uses the GLSL compiled into the binary.
    Renderer();
    explicit Renderer(std::unique_ptr<ShaderSources> sources);

    // Draws one frame at time t (for spin steps). The camera's aspect ratio is set from the
    // target first, so the picture never deforms.
    void render(scene::Scene& scene, RenderTarget& target, double timeSeconds = 0.0);

    void setOptions(const RendererOptions& options) { options_ = options; }
    const RendererOptions& options() const { return options_; }
    // What the last frame asked of GL.
    const FrameStats& lastFrameStats() const { return stats_; }
    // The camera and light buffers every program reads; their upload counts are the Observer's.
    const SharedUniforms& sharedUniforms() const { return shared_; }

    ProgramLibrary& programs() { return programs_; }

    // Teaching paths for `shadelab pitfalls` only; the default is no mistake at all.
    void setTeachingMistakes(const TeachingMistakes& mistakes) { mistakes_ = mistakes; }
    const TeachingMistakes& teachingMistakes() const { return mistakes_; }

    // The viewer's K key: the sky stops following the camera and shows as a cube.
    void setSkyAnchor(const SkyAnchor& anchor) { skyAnchor_ = anchor; }
    const SkyAnchor& skyAnchor() const { return skyAnchor_; }

    const TextureCache& textures() const { return textures_; }

    // The shadow maps (render/ShadowPass.h): their tuning for the pitfalls, their counters.
    ShadowPass& shadowPass() { return shadows_; }
    // Whether the last frame drew with shadows (a light casts them and options().shadows).
    bool shadowsOn() const { return shadowsOn_; }

private:
    struct CachedMesh {
        std::weak_ptr<const geometry::MeshData> source; // detects a freed and reused address
        std::unique_ptr<GpuMesh> gpu;
        std::unique_ptr<GpuMesh> faced; // flat shading without a geometry stage, made when used
        bool normalOffsetThreeBytes = false;
        BoundingSphere bounds; // object space
        bool levelsBuilt = false;
        std::vector<std::shared_ptr<const geometry::MeshData>> levels; // coarser, from 1
    };
    // A world-space bounding sphere, recomputed only when the object's matrix or mesh changed.
    struct CachedBounds {
        const geometry::MeshData* mesh = nullptr;
        glm::mat4 model{0.0f};
        BoundingSphere world;
    };

    CachedMesh& cachedMesh(const std::shared_ptr<const geometry::MeshData>& mesh);
    // The mesh as `shading` draws it: the shared one, or the faced copy (render/FacedMesh.h)
    // where flat shading has no geometry stage.
    const GpuMesh& gpuMesh(const std::shared_ptr<const geometry::MeshData>& mesh,
                           lighting::Shading shading = lighting::Shading::Phong);
    const GpuMesh& levelOfDetail(const scene::Object& object, const BoundingSphere& world,
                                 const scene::CameraState& camera, int viewportHeight);
    void drawNaive(const scene::Scene& scene, const std::vector<glm::mat4>& world, bool srgb);
    void drawSorted(const scene::Scene& scene, const std::vector<glm::mat4>& world, bool srgb,
                    int viewportHeight);
    // What every draw of `object` sets before it draws: output, display transform, material
    // and texture (each skipped by the program when unchanged).
    // The program variant of a draw this frame: textured, instanced, with shadows.
    ShaderVariant variant(const scene::Object& object, bool instanced) const;
    void setSurface(LightingProgram& program, const scene::Object& object, bool srgb);
    // Draws items [first, end), which drawTogether() grouped, as one instanced draw.
    void drawInstanced(LightingProgram& program, const scene::Scene& scene,
                       const std::vector<DrawItem>& items, std::size_t first, std::size_t end,
                       const std::vector<glm::mat4>& world, bool srgb);
    void drawObject(LightingProgram& program, const scene::Object& object, const glm::mat4& model,
                    const GpuMesh& mesh, bool srgb);

    TeachingMistakes mistakes_;
    RendererOptions options_;
    FrameStats stats_;
    ProgramLibrary programs_;
    SharedUniforms shared_;
    std::map<const geometry::MeshData*, CachedMesh> meshes_;
    std::vector<CachedBounds> bounds_; // by object index
    TextureCache textures_;
    lighting::DisplayTransform display_; // this frame's exposure and tone curve
    SkyPass sky_;
    InstanceBuffer instances_;
    std::vector<InstanceData> instanceData_; // one run's matrices, reused frame to frame
    SkyAnchor skyAnchor_;
    ShadowPass shadows_;
    bool shadowsOn_ = false;
};

// Renders into a new offscreen framebuffer of `size` (MSAA with samples > 1) and reads it back.
io::Image renderOffscreen(Renderer& renderer, scene::Scene& scene, scene::ImageSize size,
                          double timeSeconds = 0.0, int samples = 1);

} // namespace shadelab::render
