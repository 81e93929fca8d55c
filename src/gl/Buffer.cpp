// SPDX-License-Identifier: MIT
#include "gl/Buffer.h"

#include <stdexcept>

namespace shadelab::gl {

void detail::deleteBuffer(GLuint id) {
    glDeleteBuffers(1, &id);
}

static GLuint createBuffer() {
    GLuint id = 0;
    glGenBuffers(1, &id);
    if (id == 0) {
        throw std::runtime_error("glGenBuffers failed");
    }
    return id;
}

Buffer::Buffer(GLenum target, const void* data, std::size_t sizeInBytes, GLenum usage)
    : handle_(createBuffer()), target_(target), sizeInBytes_(sizeInBytes) {
    glBindBuffer(target_, handle_.id());
    glBufferData(target_, static_cast<GLsizeiptr>(sizeInBytes), data, usage);
    // Wrappers leave VAO 0 bound between calls, so unbinding here can detach nothing.
    glBindBuffer(target_, 0);
}

void Buffer::replace(const void* data, std::size_t sizeInBytes, GLenum usage) {
    glBindBuffer(target_, handle_.id());
    glBufferData(target_, static_cast<GLsizeiptr>(sizeInBytes), data, usage);
    glBindBuffer(target_, 0);
    sizeInBytes_ = sizeInBytes;
}

void Buffer::update(const void* data, std::size_t sizeInBytes, std::size_t offset) {
    if (offset + sizeInBytes > sizeInBytes_) {
        throw std::out_of_range("Buffer::update past the end of the buffer");
    }
    glBindBuffer(target_, handle_.id());
    glBufferSubData(target_, static_cast<GLintptr>(offset), static_cast<GLsizeiptr>(sizeInBytes),
                    data);
    glBindBuffer(target_, 0);
}

} // namespace shadelab::gl
