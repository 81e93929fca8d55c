// SPDX-License-Identifier: MIT
#pragma once
// A vertex array object: which buffer feeds which attribute, with which stride and offset.

#include <cstddef>

#include "gl/Buffer.h"
#include "gl/Handle.h"

namespace shadelab::gl {

namespace detail {
void deleteVertexArray(GLuint id);
}

struct AttributeLayout {
    GLuint location;           // see render/AttributeLocations.h
    GLint components;          // 1 to 4 floats
    std::size_t strideInBytes; // distance between consecutive vertices
    std::size_t offsetInBytes; // from the start of a vertex: a byte count, e.g. 3 * sizeof(float)
};

class VertexArray {
public:
    VertexArray();

    // Binds `buffer` as GL_ARRAY_BUFFER and describes one float attribute read from it.
    void setAttribute(const Buffer& buffer, const AttributeLayout& layout);
    // Binds an element buffer; the VAO remembers it.
    void setIndices(const Buffer& indices);

    void bind() const;
    GLuint id() const { return handle_.id(); }

private:
    Handle<detail::deleteVertexArray> handle_;
};

} // namespace shadelab::gl
