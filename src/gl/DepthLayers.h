// SPDX-License-Identifier: MIT
#pragma once
// A depth array texture with hardware comparison (GL_COMPARE_REF_TO_TEXTURE, read by a
// sampler2DArrayShadow) and the framebuffer that draws into one layer of it at a time: the
// storage of every shadow map.

#include "gl/Api.h"

#include "gl/Framebuffer.h"
#include "gl/Handle.h"
#include "gl/Texture.h"

namespace shadelab::gl {

class DepthLayers {
public:
    // `size` x `size` texels, `layers` layers of 24-bit depth. `linear`: each comparison is
    // filtered over 2x2 texels (the hardware part of PCF); else one texel (hard).
    DepthLayers(int size, int layers, bool linear);

    int size() const { return size_; }
    int layers() const { return layers_; }
    bool linear() const { return linear_; }
    void setLinear(bool linear);

    // Binds the framebuffer with `layer` as its depth attachment and the viewport to it.
    void bindLayer(int layer) const;
    void bindTexture(GLuint unit) const;

private:
    Handle<detail::deleteTexture> texture_;
    Handle<detail::deleteFramebuffer> framebuffer_;
    int size_;
    int layers_;
    bool linear_;
};

} // namespace shadelab::gl
