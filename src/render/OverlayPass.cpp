// SPDX-License-Identifier: MIT
#include "render/OverlayPass.h"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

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

void OverlayPass::drawOutline(const std::shared_ptr<const geometry::MeshData>& mesh,
                              const glm::mat4& viewProjection, const glm::mat4& model,
                              const glm::vec3& color, float widthPixels) {
    if (!mesh) {
        return;
    }
    GLint viewport[4] = {0, 0, 1, 1};
    glGetIntegerv(GL_VIEWPORT, viewport);
    program_->use();
    gl::Program::set(color_, color);
    const GpuMesh& drawn = meshes_->of(mesh);
    const glm::mat4 modelViewProjection = viewProjection * model;
    // The silhouette, into the stencil only; hidden parts too, so the outline is whole.
    gl::RenderState mark;
    mark.depthTest = false; // (which writes no depth either)
    mark.colorWrite = false;
    mark.stencil = gl::Stencil::Mark;
    Pass pass(drawnPicture, {.color = std::nullopt, .depth = false, .stencil = true}, mark);
    gl::Program::set(modelViewProjection_, modelViewProjection);
    drawn.draw();
    // The silhouette moved by the width in 12 directions, where it was not: a band around it.
    gl::RenderState band = mark;
    band.colorWrite = true;
    band.stencil = gl::Stencil::Outside;
    pass.setState(band);
    constexpr int directions = 12;
    for (int k = 0; k < directions; ++k) {
        const float angle = 6.2831853f * static_cast<float>(k) / directions;
        // A shift in clip space by (dx, dy) * w moves the picture by (dx, dy) in NDC.
        const glm::vec3 shift(
            2.0f * widthPixels * std::cos(angle) / static_cast<float>(viewport[2]),
            2.0f * widthPixels * std::sin(angle) / static_cast<float>(viewport[3]), 0.0f);
        gl::Program::set(modelViewProjection_,
                         glm::translate(glm::mat4(1.0f), shift) * modelViewProjection);
        drawn.draw();
    }
    // Whoever comes next may clear before its pass applies its state (the pick pass's
    // framebuffer clears on binding), so nothing masked is left behind.
    pass.setState(gl::RenderState{});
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
