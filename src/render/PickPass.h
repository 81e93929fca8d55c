#pragma once
// Picking by ID output (SCENE_FORMAT.md, Picking): every drawn object's number + 1 goes into a
// GL_R32UI attachment, in a pass of its own that uses the same GPU meshes and world matrices
// as the picture, so one read of one pixel answers a click for any number of objects. The
// world point there comes from the depth buffer and glm::unProject.

#include <map>
#include <memory>
#include <optional>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "gl/IdFramebuffer.h"
#include "gl/Program.h"
#include "render/GpuMesh.h"
#include "render/ShaderSources.h"
#include "scene/Scene.h"

namespace shadelab::render {

struct PickHit {
    int index = -1;     // the object's number in Scene::objects (depth first)
    glm::vec3 position; // the world point seen at the pixel's centre
};

class PickPass {
public:
    // Needs a current GL context. Uses the GLSL compiled into the binary.
    PickPass();
    explicit PickPass(std::unique_ptr<ShaderSources> sources);

    // Draws the ids of `scene` at time t into a framebuffer of `size`, kept for at().
    void draw(scene::Scene& scene, scene::ImageSize size, double timeSeconds = 0.0);

    // What is seen at pixel (x, y), (0, 0) the top-left, of the last draw; nullopt for the sky
    // or background. x and y must lie in the picture.
    std::optional<PickHit> at(int x, int y) const;

private:
    const GpuMesh& gpuMesh(const std::shared_ptr<const geometry::MeshData>& mesh);
    void drawIds(const gl::IdFramebuffer& target, const scene::Scene& scene,
                 const std::vector<glm::mat4>& world, bool depthAsId);

    std::unique_ptr<ShaderSources> sources_;
    std::unique_ptr<gl::Program> program_;
    GLint modelViewProjection_ = -1, objectId_ = -1, depthAsId_ = -1;
    std::unique_ptr<gl::IdFramebuffer> target_;
    std::unique_ptr<gl::IdFramebuffer> depthTarget_; // depth bits, without depth readback
    glm::mat4 view_{1.0f}, projection_{1.0f};

    struct CachedMesh {
        std::weak_ptr<const geometry::MeshData> source; // detects a freed and reused address
        std::unique_ptr<GpuMesh> gpu;
    };
    std::map<const geometry::MeshData*, CachedMesh> meshes_;
};

} // namespace shadelab::render
