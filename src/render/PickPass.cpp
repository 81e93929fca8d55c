// SPDX-License-Identifier: MIT
#include "render/PickPass.h"

#include <cstring>
#include <stdexcept>
#include <string>

#include <glm/ext/matrix_projection.hpp>

#include "gl/Capabilities.h"
#include "gl/Shader.h"
#include "render/Pass.h"
#include "render/ShaderComposer.h"

namespace shadelab::render {

PickPass::PickPass(std::shared_ptr<MeshCache> meshes)
    : PickPass(std::move(meshes), embeddedShaderSources()) {}

PickPass::PickPass(std::shared_ptr<MeshCache> meshes, std::unique_ptr<ShaderSources> sources)
    : meshes_(std::move(meshes)), sources_(std::move(sources)) {
    const ComposedSource vertex = composePickStage(*sources_, GL_VERTEX_SHADER);
    const ComposedSource fragment = composePickStage(*sources_, GL_FRAGMENT_SHADER);
    const gl::Shader vs(GL_VERTEX_SHADER, vertex.text, vertex.sourceNames);
    const gl::Shader fs(GL_FRAGMENT_SHADER, fragment.text, fragment.sourceNames);
    program_ =
        std::make_unique<gl::Program>(std::initializer_list<const gl::Shader*>{&vs, &fs}, "pick");
    modelViewProjection_ = program_->requiredUniform("uModelViewProjection");
    objectId_ = program_->requiredUniform("uObjectId");
    depthAsId_ = program_->requiredUniform("uDepthAsId");
}

void PickPass::draw(const scene::Scene& scene, const scene::Frame& frame, scene::ImageSize size) {
    if (frame.world.size() != scene.objects.size()) {
        throw std::logic_error("PickPass::draw with a frame of another scene");
    }
    if (!target_ || target_->width() != size.width || target_->height() != size.height) {
        target_ = std::make_unique<gl::IdFramebuffer>(size.width, size.height);
        depthTarget_.reset();
    }
    view_ = frame.camera.view;
    projection_ = frame.camera.projection;
    const std::vector<glm::mat4>& world = frame.world;
    drawIds(*target_, scene, world, false);
    // Where the depth buffer cannot be read (WebGL2), a second pass writes the depth's bits
    // as the id, into a second target: the same depth test, so the same nearest surface.
    if (!gl::capabilities().depthReadback) {
        if (!depthTarget_) {
            depthTarget_ = std::make_unique<gl::IdFramebuffer>(size.width, size.height);
        }
        drawIds(*depthTarget_, scene, world, true);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void PickPass::drawIds(const gl::IdFramebuffer& target, const scene::Scene& scene,
                       const std::vector<glm::mat4>& world, bool depthAsId) {
    // The nearest surface wins, both faces of everything: a pick sees what the picture shows,
    // open planes and leaf cards included, whatever the last frame culled.
    const Pass pass([&target] { target.bind(); }, {}, gl::RenderState{});
    // Cleared under the pass's state, not before it: a clear honours the write masks, and the
    // last frame's sky or blended pass left depth writes off, which kept the last pick's depth
    // and hid every surface from the next pick (the page's first pick after a frame).
    target.clear();
    const glm::mat4 viewProjection = projection_ * view_;
    program_->use();
    glUniform1i(depthAsId_, depthAsId ? 1 : 0);
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const scene::Object& object = scene.objects[i];
        if (!object.mesh) {
            continue; // a group: nothing to hit
        }
        gl::Program::set(modelViewProjection_, viewProjection * world[i]);
        glUniform1ui(objectId_, static_cast<GLuint>(i + 1));
        meshes_->of(object.mesh).draw();
    }
}

std::optional<PickHit> PickPass::at(int x, int y) const {
    if (!target_) {
        throw std::logic_error("PickPass::at before draw");
    }
    // Row 0 of the picture is the top; GL's row 0 is the bottom.
    const int glY = target_->height() - 1 - y;
    const std::uint32_t id = target_->idAt(x, glY);
    if (id == 0) {
        return std::nullopt;
    }
    float depth = 1.0f;
    if (depthTarget_) {
        const std::uint32_t bits = depthTarget_->idAt(x, glY);
        std::memcpy(&depth, &bits, sizeof depth);
    } else {
        depth = target_->depthAt(x, glY);
    }
    const glm::dvec4 viewport(0.0, 0.0, target_->width(), target_->height());
    // The depth was written for the pixel's centre, so unproject the centre; in double, so
    // inverting projection * view adds no error of its own.
    const glm::dvec3 window(x + 0.5, glY + 0.5, static_cast<double>(depth));
    const glm::dvec3 world =
        glm::unProject(window, glm::dmat4(view_), glm::dmat4(projection_), viewport);
    return PickHit{static_cast<int>(id) - 1, glm::vec3(world)};
}

} // namespace shadelab::render
