// SPDX-License-Identifier: MIT
#pragma once
// An offscreen framebuffer: an RGBA8 colour renderbuffer and a 24-bit depth renderbuffer.
// With samples > 1 both are multisampled (MSAA), and reading resolves them first into a
// single-sample colour buffer; samples = 1 is the plain framebuffer the reference tests use.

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
    // Throws when the size or the sample count is over the GL limits, or the driver cannot
    // complete it. `stencil`: a stencil beside the depth, for the viewer's selection outline
    // (render/OverlayPass.h); only there, since on llvmpipe a packed depth-stencil buffer
    // costs every frame about 6 % (docs/performance.md).
    Framebuffer(int width, int height, int samples = 1, bool stencil = false);

    void bind() const;
    int width() const { return width_; }
    int height() const { return height_; }
    int samples() const { return samples_; }

    // The pixels drawn so far, multisampled ones resolved (averaged) first.
    std::vector<std::uint8_t> readRgba() const;
    // Copies them, resolved the same way, into `target` (0: the window's back buffer) of the
    // same size, and leaves `target` bound for drawing.
    void blitTo(GLuint target) const;
    // The same, stretched (bilinear) over `width` x `height` pixels of the target.
    void blitScaledTo(GLuint target, int width, int height) const;

private:
    Handle<detail::deleteFramebuffer> framebuffer_;
    Handle<detail::deleteRenderbuffer> color_;
    Handle<detail::deleteRenderbuffer> depth_;
    // Only with samples > 1: where the multisampled colour is resolved before reading.
    Handle<detail::deleteFramebuffer> resolveFramebuffer_;
    Handle<detail::deleteRenderbuffer> resolveColor_;
    int width_;
    int height_;
    int samples_;
};

} // namespace shadelab::gl
