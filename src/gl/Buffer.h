// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <span>

#include "gl/Handle.h"

namespace shadelab::gl {

namespace detail {
void deleteBuffer(GLuint id);
}

// A buffer object of fixed size: uploaded once, or rewritten in place with update().
class Buffer {
public:
    Buffer(GLenum target, const void* data, std::size_t sizeInBytes, GLenum usage = GL_STATIC_DRAW);
    template <typename T>
    Buffer(GLenum target, std::span<const T> data)
        : Buffer(target, data.data(), data.size_bytes()) {}

    // Rewrites `sizeInBytes` bytes from `offset` (glBufferSubData); the size never changes.
    void update(const void* data, std::size_t sizeInBytes, std::size_t offset = 0);
    // New storage of `sizeInBytes` holding `data` (glBufferData): draws still queued with the
    // old contents keep them, so the driver need not wait for them, as it must for update().
    void replace(const void* data, std::size_t sizeInBytes, GLenum usage = GL_STREAM_DRAW);

    GLuint id() const { return handle_.id(); }
    GLenum target() const { return target_; }
    std::size_t sizeInBytes() const { return sizeInBytes_; }

private:
    Handle<detail::deleteBuffer> handle_;
    GLenum target_;
    std::size_t sizeInBytes_;
};

} // namespace shadelab::gl
