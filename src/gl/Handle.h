// SPDX-License-Identifier: MIT
#pragma once
// The one piece every wrapper shares: a GL name that is owned, moved, and deleted exactly once.

#include <utility>

#include "gl/Api.h"

namespace shadelab::gl {

template <void (*Delete)(GLuint)> class Handle {
public:
    Handle() = default;
    explicit Handle(GLuint id) : id_(id) {}
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    Handle(Handle&& other) noexcept : id_(std::exchange(other.id_, 0)) {}
    Handle& operator=(Handle&& other) noexcept {
        if (this != &other) {
            reset();
            id_ = std::exchange(other.id_, 0);
        }
        return *this;
    }
    ~Handle() { reset(); }

    GLuint id() const { return id_; }
    explicit operator bool() const { return id_ != 0; }

private:
    void reset() {
        if (id_ != 0) {
            Delete(id_);
            id_ = 0;
        }
    }
    GLuint id_ = 0;
};

} // namespace shadelab::gl
