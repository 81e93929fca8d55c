#pragma once
// The Renderer draws a Scene into a RenderTarget. PNG output, tests and the viewer all use it,
// so what the window shows is what the tests proved.

#include <map>
#include <memory>

#include "io/Image.h"
#include "render/GpuMesh.h"
#include "render/ProgramLibrary.h"
#include "render/RenderTarget.h"
#include "render/SkyPass.h"
#include "render/Teaching.h"
#include "render/TextureCache.h"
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

    ProgramLibrary& programs() { return programs_; }

    // Teaching paths for `shadelab pitfalls` only; the default is no mistake at all.
    void setTeachingMistakes(const TeachingMistakes& mistakes) { mistakes_ = mistakes; }
    const TeachingMistakes& teachingMistakes() const { return mistakes_; }

    // The viewer's K key: the sky stops following the camera and shows as a cube.
    void setSkyAnchor(const SkyAnchor& anchor) { skyAnchor_ = anchor; }
    const SkyAnchor& skyAnchor() const { return skyAnchor_; }

    const TextureCache& textures() const { return textures_; }

private:
    const GpuMesh& gpuMesh(const std::shared_ptr<const geometry::MeshData>& mesh);

    TeachingMistakes mistakes_;

    struct CachedMesh {
        std::weak_ptr<const geometry::MeshData> source; // detects a freed and reused address
        std::unique_ptr<GpuMesh> gpu;
        bool normalOffsetThreeBytes = false;
    };
    ProgramLibrary programs_;
    std::map<const geometry::MeshData*, CachedMesh> meshes_;
    TextureCache textures_;
    SkyPass sky_;
    SkyAnchor skyAnchor_;
};

// Renders into a new offscreen framebuffer of `size` and reads it back.
io::Image renderOffscreen(Renderer& renderer, scene::Scene& scene, scene::ImageSize size,
                          double timeSeconds = 0.0);

} // namespace shadelab::render
