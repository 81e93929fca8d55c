// SPDX-License-Identifier: MIT
#include "render/GpuMesh.h"

#include <cstddef>
#include <numeric>

#include "render/AttributeLocations.h"
#include "render/FacedMesh.h"

namespace shadelab::render {

using geometry::Vertex;

GpuMesh::GpuMesh(const geometry::MeshData& mesh, VertexLayout layout)
    : vertices_(GL_ARRAY_BUFFER, mesh.vertices.data(), mesh.vertices.size() * sizeof(Vertex)),
      indices_(GL_ELEMENT_ARRAY_BUFFER, mesh.indices.data(),
               mesh.indices.size() * sizeof(std::uint32_t)),
      indexCount_(static_cast<GLsizei>(mesh.indices.size())) {
    vao_.setIndices(indices_);
    // Offsets are byte counts taken from the struct itself (offsetof), never hand-counted floats.
    vao_.setAttribute(vertices_,
                      {attribute::position, 3, sizeof(Vertex), offsetof(Vertex, position)});
    // The teaching mistake passes 3 where 3 * sizeof(float) bytes were meant.
    const std::size_t normalOffset =
        layout == VertexLayout::NormalOffsetThreeBytes ? 3 : offsetof(Vertex, normal);
    vao_.setAttribute(vertices_, {attribute::normal, 3, sizeof(Vertex), normalOffset});
    vao_.setAttribute(vertices_,
                      {attribute::tangent, 3, sizeof(Vertex), offsetof(Vertex, tangent)});
    vao_.setAttribute(vertices_, {attribute::uv, 2, sizeof(Vertex), offsetof(Vertex, uv)});
}

GpuMesh::GpuMesh(gl::Buffer vertices, gl::Buffer indices, GLsizei indexCount)
    : vertices_(std::move(vertices)), indices_(std::move(indices)), indexCount_(indexCount) {
    vao_.setIndices(indices_);
    constexpr std::size_t stride = sizeof(FacedVertex);
    constexpr std::size_t base = offsetof(FacedVertex, vertex);
    vao_.setAttribute(vertices_,
                      {attribute::position, 3, stride, base + offsetof(Vertex, position)});
    vao_.setAttribute(vertices_, {attribute::normal, 3, stride, base + offsetof(Vertex, normal)});
    vao_.setAttribute(vertices_, {attribute::tangent, 3, stride, base + offsetof(Vertex, tangent)});
    vao_.setAttribute(vertices_, {attribute::uv, 2, stride, base + offsetof(Vertex, uv)});
    vao_.setAttribute(vertices_,
                      {attribute::faceCentre, 3, stride, offsetof(FacedVertex, faceCentre)});
}

GpuMesh GpuMesh::faced(const geometry::MeshData& mesh) {
    const std::vector<FacedVertex> vertices = facedVertices(mesh);
    std::vector<std::uint32_t> indices(vertices.size());
    std::iota(indices.begin(), indices.end(), 0u);
    return GpuMesh(
        gl::Buffer(GL_ARRAY_BUFFER, vertices.data(), vertices.size() * sizeof(FacedVertex)),
        gl::Buffer(GL_ELEMENT_ARRAY_BUFFER, indices.data(), indices.size() * sizeof(std::uint32_t)),
        static_cast<GLsizei>(indices.size()));
}

void GpuMesh::draw() const {
    vao_.bind();
    glDrawElements(GL_TRIANGLES, indexCount_, GL_UNSIGNED_INT, nullptr);
    glBindVertexArray(0);
}

} // namespace shadelab::render
