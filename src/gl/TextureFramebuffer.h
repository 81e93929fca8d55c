// SPDX-License-Identifier: MIT
#pragma once
// A framebuffer that draws into one level of one face of a texture (no depth), for passes
// that compute a texture on the GPU: the environment maps' prefiltering. Move-only.

#include "gl/Framebuffer.h"
#include "gl/Handle.h"
#include "gl/Texture.h"

namespace shadelab::gl {

class TextureFramebuffer {
public:
    TextureFramebuffer();
    // Binds the framebuffer with `face` (GL_TEXTURE_2D, or a GL_TEXTURE_CUBE_MAP_* face) of
    // `texture` at `level` as its colour, and the viewport to that level's `size` squared.
    // Throws where the driver cannot draw into the texture's format.
    void attach(const Texture& texture, GLenum face, int level, int size);

private:
    Handle<detail::deleteFramebuffer> framebuffer_;
};

} // namespace shadelab::gl
