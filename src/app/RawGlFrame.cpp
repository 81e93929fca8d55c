// SPDX-License-Identifier: MIT
#include "app/RawGlFrame.h"

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include <epoxy/gl.h>
#include <glm/gtc/type_ptr.hpp>

#include "lighting/Registry.h"
#include "render/MaterialBlock.h"
#include "render/ShaderComposer.h"
#include "render/UniformBlocks.h"
#include "scene/Transform.h"

namespace shadelab::app {

struct RawGlFrame::State {
    GLuint framebuffer = 0, color = 0, depth = 0, program = 0, cameraBuffer = 0, lightsBuffer = 0,
           materialBuffer = 0;
    int width = 0, height = 0;
    struct Draw {
        GLuint vao, vbo, ibo;
        GLsizei count;
        glm::mat4 model;
        glm::mat3 normalMatrix;
        lighting::Material material;
    };
    std::vector<Draw> draws;
    GLint uModel = -1, uNormalMatrix = -1;
    glm::vec3 clear{0.0f};
};

static GLuint compile(GLenum stage, const std::string& text) {
    const GLuint shader = glCreateShader(stage);
    const char* source = text.c_str();
    glShaderSource(shader, 1, &source, nullptr);
    glCompileShader(shader);
    GLint ok = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (ok != GL_TRUE) {
        throw std::runtime_error("the raw-GL benchmark shader failed to compile");
    }
    return shader;
}

RawGlFrame::RawGlFrame(const scene::Scene& scene, int width, int height)
    : state_(std::make_unique<State>()) {
    State& s = *state_;
    s.width = width;
    s.height = height;
    s.clear = scene.background;
    glGenFramebuffers(1, &s.framebuffer);
    glGenRenderbuffers(1, &s.color);
    glGenRenderbuffers(1, &s.depth);
    glBindRenderbuffer(GL_RENDERBUFFER, s.color);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    glBindRenderbuffer(GL_RENDERBUFFER, s.depth);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
    glBindFramebuffer(GL_FRAMEBUFFER, s.framebuffer);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, s.color);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, s.depth);

    // The identical shader: the engine's composed GLSL for the first object's model/shading.
    const lighting::Material& first = scene.materialOf(0);
    const auto sources = render::embeddedShaderSources();
    s.program = glCreateProgram();
    std::vector<GLuint> shaders;
    for (GLenum stage : render::stagesFor(first.shading)) {
        shaders.push_back(
            compile(stage, render::composeStage(*sources, first.model, first.shading, stage).text));
        glAttachShader(s.program, shaders.back());
    }
    glLinkProgram(s.program);
    for (GLuint shader : shaders) {
        glDeleteShader(shader);
    }
    glUseProgram(s.program);
    const auto at = [&](const char* name) { return glGetUniformLocation(s.program, name); };
    s.uModel = at("uModel");
    s.uNormalMatrix = at("uNormalMatrix");

    // Camera and lights once: they do not change between frames.
    const scene::CameraState camera =
        scene::computeCameraState(scene.camera.desc(), static_cast<float>(width) / height);
    // The same two std140 blocks as the engine's, filled once with bare GL calls.
    const render::CameraBlock cameraBlock = render::packCamera(camera);
    const render::LightsBlock lightsBlock = render::packLights(scene.lights.state());
    glGenBuffers(1, &s.cameraBuffer);
    glBindBuffer(GL_UNIFORM_BUFFER, s.cameraBuffer);
    glBufferData(GL_UNIFORM_BUFFER, sizeof(cameraBlock), &cameraBlock, GL_STATIC_DRAW);
    glGenBuffers(1, &s.lightsBuffer);
    glBindBuffer(GL_UNIFORM_BUFFER, s.lightsBuffer);
    glBufferData(GL_UNIFORM_BUFFER, sizeof(lightsBlock), &lightsBlock, GL_STATIC_DRAW);
    glBindBuffer(GL_UNIFORM_BUFFER, 0);
    glUniformBlockBinding(s.program, glGetUniformBlockIndex(s.program, "Camera"),
                          render::cameraBlockBinding);
    glUniformBlockBinding(s.program, glGetUniformBlockIndex(s.program, "Lights"),
                          render::lightsBlockBinding);
    glGenBuffers(1, &s.materialBuffer);
    glUniformBlockBinding(s.program, glGetUniformBlockIndex(s.program, "MaterialBlock"),
                          render::materialBlockBinding);
    glUniform1i(at("uSrgb"), 0);

    for (const scene::Object& object : scene.objects) {
        State::Draw d{};
        glGenVertexArrays(1, &d.vao);
        glBindVertexArray(d.vao);
        glGenBuffers(1, &d.vbo);
        glBindBuffer(GL_ARRAY_BUFFER, d.vbo);
        glBufferData(
            GL_ARRAY_BUFFER,
            static_cast<GLsizeiptr>(object.mesh->vertices.size() * sizeof(geometry::Vertex)),
            object.mesh->vertices.data(), GL_STATIC_DRAW);
        glGenBuffers(1, &d.ibo);
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, d.ibo);
        glBufferData(GL_ELEMENT_ARRAY_BUFFER,
                     static_cast<GLsizeiptr>(object.mesh->indices.size() * sizeof(std::uint32_t)),
                     object.mesh->indices.data(), GL_STATIC_DRAW);
        const GLsizei stride = sizeof(geometry::Vertex);
        glEnableVertexAttribArray(0);
        glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride,
                              reinterpret_cast<void*>(offsetof(geometry::Vertex, position)));
        glEnableVertexAttribArray(1);
        glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride,
                              reinterpret_cast<void*>(offsetof(geometry::Vertex, normal)));
        glEnableVertexAttribArray(2);
        glVertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, stride,
                              reinterpret_cast<void*>(offsetof(geometry::Vertex, tangent)));
        glBindVertexArray(0);
        d.count = static_cast<GLsizei>(object.mesh->indices.size());
        d.model = object.transform.matrix(0.0);
        d.normalMatrix = scene::normalMatrix(d.model);
        d.material = scene.materialOf(object);
        s.draws.push_back(d);
    }
}

RawGlFrame::~RawGlFrame() {
    State& s = *state_;
    for (const State::Draw& d : s.draws) {
        glDeleteVertexArrays(1, &d.vao);
        glDeleteBuffers(1, &d.vbo);
        glDeleteBuffers(1, &d.ibo);
    }
    glDeleteProgram(s.program);
    glDeleteBuffers(1, &s.cameraBuffer);
    glDeleteBuffers(1, &s.lightsBuffer);
    glDeleteBuffers(1, &s.materialBuffer);
    glDeleteRenderbuffers(1, &s.color);
    glDeleteRenderbuffers(1, &s.depth);
    glDeleteFramebuffers(1, &s.framebuffer);
}

void RawGlFrame::draw() {
    State& s = *state_;
    glBindFramebuffer(GL_FRAMEBUFFER, s.framebuffer);
    glViewport(0, 0, s.width, s.height);
    glClearColor(s.clear.r, s.clear.g, s.clear.b, 1.0f);
    glEnable(GL_DEPTH_TEST);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glUseProgram(s.program);
    // The engine's renderer shares the context and the binding points: bind ours each frame.
    glBindBufferBase(GL_UNIFORM_BUFFER, render::cameraBlockBinding, s.cameraBuffer);
    glBindBufferBase(GL_UNIFORM_BUFFER, render::lightsBlockBinding, s.lightsBuffer);
    glBindBufferBase(GL_UNIFORM_BUFFER, render::materialBlockBinding, s.materialBuffer);
    const lighting::Material* uploaded = nullptr;
    for (const State::Draw& d : s.draws) {
        // Per object, what the engine sets: the matrices, and the material block when it changed.
        glUniformMatrix4fv(s.uModel, 1, GL_FALSE, glm::value_ptr(d.model));
        glUniformMatrix3fv(s.uNormalMatrix, 1, GL_FALSE, glm::value_ptr(d.normalMatrix));
        if (uploaded == nullptr || !(*uploaded == d.material)) {
            const std::vector<std::byte> block = render::packMaterial(d.material);
            glBufferData(GL_UNIFORM_BUFFER, static_cast<GLsizeiptr>(block.size()), block.data(),
                         GL_STREAM_DRAW);
            uploaded = &d.material;
        }
        glBindVertexArray(d.vao);
        glDrawElements(GL_TRIANGLES, d.count, GL_UNSIGNED_INT, nullptr);
    }
    glBindVertexArray(0);
    glFinish();
}

} // namespace shadelab::app
