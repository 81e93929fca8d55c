// SPDX-License-Identifier: MIT
#pragma once
// Picking by ID output (SCENE_FORMAT.md, Picking): every drawn object's number + 1 goes into a
// GL_R32UI attachment, in a pass of its own that draws the picture's GPU meshes (a shared
// MeshCache) with a frame's world matrices (scene/Frame.h), so one read of one pixel answers a
// click for any number of objects. The world point there comes from the depth buffer and
// glm::unProject.

#include <memory>
#include <optional>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "gl/IdFramebuffer.h"
#include "gl/Program.h"
#include "render/MeshCache.h"
#include "render/ShaderSources.h"
#include "scene/Frame.h"
#include "scene/Scene.h"

namespace shadelab::render {

struct PickHit {
    int index = -1;     // the object's number in Scene::objects (depth first)
    glm::vec3 position; // the world point seen at the pixel's centre
};

class PickPass {
public:
    // Needs a current GL context. Draws the meshes of `meshes` (the renderer's, to share its
    // copies, or a cache of its own) with the GLSL compiled into the binary or `sources`.
    explicit PickPass(std::shared_ptr<MeshCache> meshes = std::make_shared<MeshCache>());
    PickPass(std::shared_ptr<MeshCache> meshes, std::unique_ptr<ShaderSources> sources);

    // Draws the ids of `scene` as `frame` places it into a framebuffer of `size`, kept for
    // at(). The frame must be of this scene, at the aspect ratio of `size`.
    void draw(const scene::Scene& scene, const scene::Frame& frame, scene::ImageSize size);

    // What is seen at pixel (x, y), (0, 0) the top-left, of the last draw; nullopt for the sky
    // or background. x and y must lie in the picture.
    std::optional<PickHit> at(int x, int y) const;

private:
    void drawIds(const gl::IdFramebuffer& target, const scene::Scene& scene,
                 const std::vector<glm::mat4>& world, bool depthAsId);

    std::shared_ptr<MeshCache> meshes_;
    std::unique_ptr<ShaderSources> sources_;
    std::unique_ptr<gl::Program> program_;
    GLint modelViewProjection_ = -1, objectId_ = -1, depthAsId_ = -1;
    std::unique_ptr<gl::IdFramebuffer> target_;
    std::unique_ptr<gl::IdFramebuffer> depthTarget_; // depth bits, without depth readback
    glm::mat4 view_{1.0f}, projection_{1.0f};
};

} // namespace shadelab::render
