// SPDX-License-Identifier: MIT
#pragma once
// An offscreen framebuffer for picking: one unsigned-integer colour attachment (GL_R32UI) for
// object numbers, and a 32-bit float depth attachment from which a pixel's world point is
// recovered.

#include <cstdint>

#include "gl/Handle.h"

namespace shadelab::gl {

namespace detail {
void deleteFramebuffer(GLuint id);
void deleteRenderbuffer(GLuint id);
} // namespace detail

class IdFramebuffer {
public:
    // Throws when the size is over the GL limits or the driver cannot complete it.
    IdFramebuffer(int width, int height);

    // Binds it and sets the viewport.
    void bind() const;
    // Clears the bound target's ids to 0 and its depth to 1. The clear honours the depth and
    // colour write masks, as glClear does: call it with both on (render::Pass's state).
    void clear() const;
    int width() const { return width_; }
    int height() const { return height_; }

    // The id and depth at pixel (x, y) counted from the BOTTOM row, as GL counts.
    std::uint32_t idAt(int x, int yFromBottom) const;
    float depthAt(int x, int yFromBottom) const;

private:
    Handle<detail::deleteFramebuffer> framebuffer_;
    Handle<detail::deleteRenderbuffer> ids_;
    Handle<detail::deleteRenderbuffer> depth_;
    int width_;
    int height_;
};

} // namespace shadelab::gl
