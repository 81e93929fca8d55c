// SPDX-License-Identifier: MIT
#pragma once
// The viewer's overlay, drawn over a finished frame: an outline in one colour around the
// selected object's silhouette (what a click selected, leaving its shading to be seen), and
// polylines such as a Bezier curve and its control polygon. Its own small program, so the
// lighting programs stay as they are.

#include <memory>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "geometry/MeshData.h"
#include "gl/Program.h"
#include "render/MeshCache.h"
#include "render/ShaderSources.h"

namespace shadelab::render {

class OverlayPass {
public:
    // Needs a current GL context. Draws the meshes of `meshes` (the renderer's, so the outline
    // is the picture's own copy), with the GLSL compiled into the binary.
    explicit OverlayPass(std::shared_ptr<MeshCache> meshes = std::make_shared<MeshCache>());

    // A band `widthPixels` wide just outside the silhouette of the mesh, with `model` under the
    // camera's `viewProjection`, over everything, and never over the object itself: the mesh
    // marks the stencil, then copies of it moved by the width in 12 directions are drawn where
    // nothing was marked. Needs a stencil buffer in the target (the window's, an FBO's).
    void drawOutline(const std::shared_ptr<const geometry::MeshData>& mesh,
                     const glm::mat4& viewProjection, const glm::mat4& model,
                     const glm::vec3& color, float widthPixels = 2.0f);
    // A polyline through world-space `points`, always on top.
    void drawPolyline(const std::vector<glm::vec3>& points, const glm::mat4& viewProjection,
                      const glm::vec3& color);
    // Filled triangles, three points each, always on top (the viewer's light markers, given
    // in normalised device coordinates with an identity `viewProjection`).
    void drawTriangles(const std::vector<glm::vec3>& points, const glm::mat4& viewProjection,
                       const glm::vec3& color);

private:
    // Points made anew for one draw of `mode`, without the depth test.
    void drawOnTop(const std::vector<glm::vec3>& points, const glm::mat4& viewProjection,
                   const glm::vec3& color, GLenum mode);

    std::unique_ptr<ShaderSources> sources_;
    std::unique_ptr<gl::Program> program_;
    GLint modelViewProjection_ = -1, color_ = -1;
    std::shared_ptr<MeshCache> meshes_;
};

} // namespace shadelab::render
