// SPDX-License-Identifier: MIT
#include "gl/VertexArray.h"

#include <cstdint>
#include <stdexcept>

namespace shadelab::gl {

void detail::deleteVertexArray(GLuint id) {
    glDeleteVertexArrays(1, &id);
}

static GLuint createVertexArray() {
    GLuint id = 0;
    glGenVertexArrays(1, &id);
    if (id == 0) {
        throw std::runtime_error("glGenVertexArrays failed");
    }
    return id;
}

VertexArray::VertexArray() : handle_(createVertexArray()) {}

void VertexArray::setAttribute(const Buffer& buffer, const AttributeLayout& layout) {
    bind();
    glBindBuffer(GL_ARRAY_BUFFER, buffer.id());
    glEnableVertexAttribArray(layout.location);
    // GL takes the byte offset disguised as a pointer; it is a count of bytes, never of floats.
    glVertexAttribPointer(
        layout.location, layout.components, GL_FLOAT, GL_FALSE,
        static_cast<GLsizei>(layout.strideInBytes),
        reinterpret_cast<const void*>(static_cast<std::uintptr_t>(layout.offsetInBytes)));
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glBindVertexArray(0);
}

void VertexArray::setIndices(const Buffer& indices) {
    bind();
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices.id());
    glBindVertexArray(0);
}

void VertexArray::bind() const {
    glBindVertexArray(handle_.id());
}

} // namespace shadelab::gl
