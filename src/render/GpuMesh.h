// SPDX-License-Identifier: MIT
#pragma once
// MeshData on the GPU: one interleaved vertex buffer, one index buffer, one VAO.
// It knows nothing of shaders; a program draws it.

#include "geometry/MeshData.h"
#include "gl/Buffer.h"
#include "gl/VertexArray.h"

namespace shadelab::render {

// How the vertex layout is described to GL: right, or with teaching mistake (c)'s (void*)3
// normal offset (render/Teaching.h).
enum class VertexLayout { Correct, NormalOffsetThreeBytes };

class GpuMesh {
public:
    explicit GpuMesh(const geometry::MeshData& mesh, VertexLayout layout = VertexLayout::Correct);
    // Three vertices per triangle, each carrying its face (render/FacedMesh.h): what flat
    // shading draws where there is no geometry stage (gl::Capabilities::geometryShaders).
    static GpuMesh faced(const geometry::MeshData& mesh);

    void draw() const;
    // Binds the VAO and leaves it bound: for a caller that adds per-instance attributes to it
    // and draws instanced (render/InstanceBuffer.h).
    void bind() const { vao_.bind(); }
    GLsizei indexCount() const { return indexCount_; }

private:
    GpuMesh(gl::Buffer vertices, gl::Buffer indices, GLsizei indexCount);

    gl::VertexArray vao_;
    gl::Buffer vertices_;
    gl::Buffer indices_;
    GLsizei indexCount_;
};

} // namespace shadelab::render
