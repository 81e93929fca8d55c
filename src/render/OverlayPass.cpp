// SPDX-License-Identifier: MIT
#include "render/OverlayPass.h"

#include "gl/Buffer.h"
#include "gl/Shader.h"
#include "gl/VertexArray.h"
#include "render/AttributeLocations.h"
#include "render/Pass.h"
#include "render/ShaderComposer.h"

namespace shadelab::render {
namespace {

// The overlay draws over the picture just drawn, into the target that is still bound.
void drawnPicture() {}

} // namespace

OverlayPass::OverlayPass(std::shared_ptr<MeshCache> meshes)
    : sources_(embeddedShaderSources()), meshes_(std::move(meshes)) {
    const ComposedSource vertex = composeOverlayStage(*sources_, GL_VERTEX_SHADER);
    const ComposedSource fragment = composeOverlayStage(*sources_, GL_FRAGMENT_SHADER);
    const gl::Shader vs(GL_VERTEX_SHADER, vertex.text, vertex.sourceNames);
    const gl::Shader fs(GL_FRAGMENT_SHADER, fragment.text, fragment.sourceNames);
    program_ = std::make_unique<gl::Program>(std::initializer_list<const gl::Shader*>{&vs, &fs},
                                             "overlay");
    modelViewProjection_ = program_->requiredUniform("uModelViewProjection");
    color_ = program_->requiredUniform("uColor");
}

void OverlayPass::drawWireframe(const std::shared_ptr<const geometry::MeshData>& mesh,
                                const glm::mat4& viewProjection, const glm::mat4& model,
                                const glm::vec3& color) {
    if (!mesh) {
        return;
    }
    program_->use();
    gl::Program::set(modelViewProjection_, viewProjection * model);
    gl::Program::set(color_, color);
    // Lines at the surface's own depth would fight it; pulled forwards they win.
    gl::RenderState state;
    state.depthFunc = gl::DepthFunc::LessEqual;
    state.offsetSlope = -1.0f;
    state.offsetUnits = -1.0f;
    state.polygonMode = gl::PolygonMode::Line;
    const Pass pass(drawnPicture, {}, state);
    meshes_->of(mesh).draw();
}

void OverlayPass::drawPolyline(const std::vector<glm::vec3>& points,
                               const glm::mat4& viewProjection, const glm::vec3& color) {
    if (points.size() >= 2) {
        drawOnTop(points, viewProjection, color, GL_LINE_STRIP);
    }
}

void OverlayPass::drawTriangles(const std::vector<glm::vec3>& points,
                                const glm::mat4& viewProjection, const glm::vec3& color) {
    if (points.size() >= 3) {
        drawOnTop(points, viewProjection, color, GL_TRIANGLES);
    }
}

void OverlayPass::drawOnTop(const std::vector<glm::vec3>& points, const glm::mat4& viewProjection,
                            const glm::vec3& color, GLenum mode) {
    // A few dozen points, made anew when drawn: not worth keeping on the GPU.
    const gl::Buffer buffer(GL_ARRAY_BUFFER, points.data(), points.size() * sizeof(glm::vec3));
    gl::VertexArray vao;
    vao.setAttribute(buffer, {attribute::position, 3, sizeof(glm::vec3), 0});
    program_->use();
    gl::Program::set(modelViewProjection_, viewProjection);
    gl::Program::set(color_, color);
    gl::RenderState state;
    state.depthTest = false; // handles and markers stay visible through the scene
    const Pass pass(drawnPicture, {}, state);
    vao.bind();
    glDrawArrays(mode, 0, static_cast<GLsizei>(points.size()));
}

} // namespace shadelab::render
