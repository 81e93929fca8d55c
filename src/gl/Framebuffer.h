#pragma once
// An offscreen framebuffer: an RGBA8 colour renderbuffer and a 24-bit depth renderbuffer.

#include <cstdint>
#include <vector>

#include "gl/Handle.h"

namespace shadelab::gl {

namespace detail {
void deleteFramebuffer(GLuint id);
void deleteRenderbuffer(GLuint id);
} // namespace detail

// Reads RGBA8 pixels of a framebuffer (0 = the window's back buffer), row 0 at the TOP:
// GL's row 0 is the bottom, PNG's is the top.
std::vector<std::uint8_t> readRgbaTopDown(GLuint framebuffer, int width, int height);

class Framebuffer {
public:
    // Throws when the size is over the GL limits or the driver cannot complete it.
    Framebuffer(int width, int height);

    void bind() const;
    int width() const { return width_; }
    int height() const { return height_; }

    std::vector<std::uint8_t> readRgba() const {
        return readRgbaTopDown(framebuffer_.id(), width_, height_);
    }

private:
    Handle<detail::deleteFramebuffer> framebuffer_;
    Handle<detail::deleteRenderbuffer> color_;
    Handle<detail::deleteRenderbuffer> depth_;
    int width_;
    int height_;
};

} // namespace shadelab::gl
