// SPDX-License-Identifier: MIT
#include "render/InstanceBuffer.h"

#include <cstddef>
#include <cstdint>

#include "render/AttributeLocations.h"

namespace shadelab::render {
namespace {

// Points `columns` consecutive locations from `location` at one matrix per instance.
void instanceMatrix(GLuint location, GLint rows, int columns, std::size_t offset) {
    for (int c = 0; c < columns; ++c) {
        const GLuint at = location + static_cast<GLuint>(c);
        glEnableVertexAttribArray(at);
        const std::size_t columnOffset =
            offset + static_cast<std::size_t>(c * rows) * sizeof(float);
        glVertexAttribPointer(
            at, rows, GL_FLOAT, GL_FALSE, sizeof(InstanceData),
            reinterpret_cast<const void*>(static_cast<std::uintptr_t>(columnOffset)));
        glVertexAttribDivisor(at, 1); // the next matrix for the next instance, not vertex
    }
}

} // namespace

// The two matrices' columns are one run of locations, switched off together after a draw.
static_assert(attribute::instanceNormalMatrix == attribute::instanceModel + 4);

void InstanceBuffer::draw(const GpuMesh& mesh, const std::vector<InstanceData>& instances) {
    const std::size_t bytes = instances.size() * sizeof(InstanceData);
    // Fresh storage for every run: a software rasteriser still drawing the previous run from
    // this buffer would otherwise make the upload wait for it.
    buffer_.replace(instances.data(), bytes);
    mesh.bind();
    glBindBuffer(GL_ARRAY_BUFFER, buffer_.id());
    instanceMatrix(attribute::instanceModel, 4, 4, offsetof(InstanceData, model));
    instanceMatrix(attribute::instanceNormalMatrix, 3, 3, offsetof(InstanceData, normalMatrix));
    glDrawElementsInstanced(GL_TRIANGLES, mesh.indexCount(), GL_UNSIGNED_INT, nullptr,
                            static_cast<GLsizei>(instances.size()));
    // The mesh's VAO is shared with every other draw of it (the plain programs, the shadow,
    // pick and overlay passes): it is left as it was, with no per-instance array switched on.
    for (GLuint at = attribute::instanceModel; at < attribute::instanceNormalMatrix + 3; ++at) {
        glVertexAttribDivisor(at, 0);
        glDisableVertexAttribArray(at);
    }
    glBindVertexArray(0);
}

} // namespace shadelab::render
