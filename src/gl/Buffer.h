#pragma once
#include <cstddef>
#include <span>

#include "gl/Handle.h"

namespace shadelab::gl {

namespace detail {
void deleteBuffer(GLuint id);
}

// A buffer object with immutable-size contents, uploaded once.
class Buffer {
public:
    Buffer(GLenum target, const void* data, std::size_t sizeInBytes, GLenum usage = GL_STATIC_DRAW);
    template <typename T>
    Buffer(GLenum target, std::span<const T> data)
        : Buffer(target, data.data(), data.size_bytes()) {}

    GLuint id() const { return handle_.id(); }
    GLenum target() const { return target_; }
    std::size_t sizeInBytes() const { return sizeInBytes_; }

private:
    Handle<detail::deleteBuffer> handle_;
    GLenum target_;
    std::size_t sizeInBytes_;
};

} // namespace shadelab::gl
