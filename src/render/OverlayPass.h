// SPDX-License-Identifier: MIT
#pragma once
// The viewer's overlay, drawn over a finished frame: the selected object as a wireframe in one
// colour (the outline that says what a click selected), and polylines such as a Bezier curve
// and its control polygon. Its own small program, so the lighting programs stay as they are.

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

    // The mesh's triangle edges, with `model` under the camera's `viewProjection`; on top of
    // the surface (depth test <=, pulled a little towards the eye) but hidden behind others.
    void drawWireframe(const std::shared_ptr<const geometry::MeshData>& mesh,
                       const glm::mat4& viewProjection, const glm::mat4& model,
                       const glm::vec3& color);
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
