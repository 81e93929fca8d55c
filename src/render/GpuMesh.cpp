#include "render/GpuMesh.h"

#include <cstddef>

#include "render/AttributeLocations.h"

namespace shadelab::render {

using geometry::Vertex;

GpuMesh::GpuMesh(const geometry::MeshData& mesh, bool normalOffsetThreeBytes)
    : vertices_(GL_ARRAY_BUFFER, mesh.vertices.data(), mesh.vertices.size() * sizeof(Vertex)),
      indices_(GL_ELEMENT_ARRAY_BUFFER, mesh.indices.data(),
               mesh.indices.size() * sizeof(std::uint32_t)),
      indexCount_(static_cast<GLsizei>(mesh.indices.size())) {
    vao_.setIndices(indices_);
    // Offsets are byte counts taken from the struct itself (offsetof), never hand-counted floats.
    vao_.setAttribute(vertices_,
                      {attribute::position, 3, sizeof(Vertex), offsetof(Vertex, position)});
    // The teaching mistake passes 3 where 3 * sizeof(float) bytes were meant.
    const std::size_t normalOffset = normalOffsetThreeBytes ? 3 : offsetof(Vertex, normal);
    vao_.setAttribute(vertices_, {attribute::normal, 3, sizeof(Vertex), normalOffset});
    vao_.setAttribute(vertices_,
                      {attribute::tangent, 3, sizeof(Vertex), offsetof(Vertex, tangent)});
    vao_.setAttribute(vertices_, {attribute::uv, 2, sizeof(Vertex), offsetof(Vertex, uv)});
}

void GpuMesh::draw() const {
    vao_.bind();
    glDrawElements(GL_TRIANGLES, indexCount_, GL_UNSIGNED_INT, nullptr);
    glBindVertexArray(0);
}

} // namespace shadelab::render
