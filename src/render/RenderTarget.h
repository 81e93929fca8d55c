// SPDX-License-Identifier: MIT
#pragma once
// Where the Renderer draws: an offscreen framebuffer (PNG output, tests) or a window.
// The target owns the size, so the camera's aspect ratio always comes from it.

#include "gl/Framebuffer.h"
#include "io/Image.h"

namespace shadelab::render {

class RenderTarget {
public:
    virtual ~RenderTarget() = default;
    virtual int width() const = 0;
    virtual int height() const = 0;
    // Binds the target for drawing and sets the viewport to its full size.
    virtual void bind() = 0;
    float aspectRatio() const { return static_cast<float>(width()) / static_cast<float>(height()); }
};

class FramebufferTarget final : public RenderTarget {
public:
    // Throws std::invalid_argument for a size or sample count over the GL limit. samples > 1
    // is MSAA, for figures; what is compared with the CPU reference keeps 1. `stencil` for the
    // viewer's selection outline (gl::Framebuffer).
    FramebufferTarget(int width, int height, int samples = 1, bool stencil = false)
        : framebuffer_(width, height, samples, stencil) {}
    int width() const override { return framebuffer_.width(); }
    int height() const override { return framebuffer_.height(); }
    void bind() override { framebuffer_.bind(); }

    // The pixels drawn so far, row 0 at the top.
    io::Image readBack() const;
    // Copies them (resolved) into the window's back buffer, of the same size, and binds it.
    void copyToWindow() const { framebuffer_.blitTo(0); }
    // Stretched over a window of another size (the viewer's reduced moving frames).
    void copyToWindow(int width, int height) const { framebuffer_.blitScaledTo(0, width, height); }
    int samples() const { return framebuffer_.samples(); }

private:
    gl::Framebuffer framebuffer_;
};

// The default framebuffer of the current context (a window), sized by its owner.
class DefaultFramebufferTarget final : public RenderTarget {
public:
    void resize(int width, int height) {
        width_ = width;
        height_ = height;
    }
    int width() const override { return width_; }
    int height() const override { return height_; }
    void bind() override;
    io::Image readBack() const; // reads the back buffer before a swap

private:
    int width_ = 1;
    int height_ = 1;
};

} // namespace shadelab::render
