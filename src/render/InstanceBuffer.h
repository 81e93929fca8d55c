// SPDX-License-Identifier: MIT
#pragma once
// Instanced draws: one glDrawElementsInstanced for a run of objects that share a program, a
// material, a texture and a mesh, each instance with its own model and normal matrix read from
// vertex attributes (the INSTANCED programs of surface.vert). What it saves is the CPU side of
// a draw call and its two matrix uploads; every instance is still transformed and rasterised.

#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

#include "gl/Buffer.h"
#include "render/GpuMesh.h"

namespace shadelab::render {

// One instance as the vertex shader reads it: the model matrix (locations 4 to 7, one column
// each) and the normal matrix (8 to 10), tightly packed.
struct InstanceData {
    glm::mat4 model;
    glm::mat3 normalMatrix;
};

class InstanceBuffer {
public:
    // Needs a current GL context, as the Renderer that holds it does.
    InstanceBuffer() = default;

    // Uploads `instances` and draws `mesh` once for each. Needs the instanced program in use.
    void draw(const GpuMesh& mesh, const std::vector<InstanceData>& instances);

private:
    gl::Buffer buffer_{GL_ARRAY_BUFFER, nullptr, 0, GL_STREAM_DRAW}; // storage given per run
};

} // namespace shadelab::render
