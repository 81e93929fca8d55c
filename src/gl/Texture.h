// SPDX-License-Identifier: MIT
#pragma once
// A texture object: a 2D image or a cube map, sRGB-encoded 8-bit RGBA, so the driver decodes
// each texel to linear before it filters (filtering in sRGB would darken every edge).
//
// Move-only, like every wrapper here. It is bound by the program that samples it, to that
// program's unit (bind), never left bound as global state by whoever made it.

#include <array>
#include <cstdint>

#include "gl/Handle.h"

namespace shadelab::gl {

namespace detail {
void deleteTexture(GLuint id);
}

enum class Wrap { Repeat, ClampToEdge, MirroredRepeat };
// Nearest and linear read the base level only (no mipmaps are made); trilinear blends two
// mipmap levels; anisotropic is trilinear with GL_TEXTURE_MAX_ANISOTROPY set.
enum class Filter { Nearest, Linear, Trilinear, Anisotropic };

struct Filtering {
    Filter filter = Filter::Trilinear;
    float anisotropy = 1.0f; // anisotropic only; capped at maxAnisotropy()
};

// GL_MAX_TEXTURE_MAX_ANISOTROPY, or 1 where the driver has no anisotropic filtering (GL 4.6
// core, or the ARB or EXT extension; WebGL2 leaves it out, gl/Capabilities.h).
float maxAnisotropy();

class Texture {
public:
    // rgba holds width x height texels, the first row being t = 0 (the bottom of a picture).
    // Mipmaps are generated where the filter reads them.
    static Texture srgb2D(int width, int height, const std::uint8_t* rgba, Wrap wrapS, Wrap wrapT,
                          Filtering filtering = {});
    // The same for data, not colour (a normal, roughness or occlusion map): each texel read as
    // stored, with no sRGB decode, and filtered at 16 bits a channel (GL_RGBA16; GL_RGBA8 on
    // WebGL2), so that a filtered normal is not rounded to 8 bits.
    static Texture linear2D(int width, int height, const std::uint8_t* rgba, Wrap wrapS, Wrap wrapT,
                            Filtering filtering = {});
    // Six square faces of `side` texels in GL's order (+x, -x, +y, -y, +z, -z); each face's
    // first row is t = 0 in GL's cube-map convention. Clamped at the face edges.
    static Texture srgbCube(int side, const std::array<const std::uint8_t*, 6>& faces);
    // Half-float RGBA for light beyond 8 bits (the environment maps, render/EnvironmentMaps.h),
    // clamped at the edges and filtered linearly. A cube of `levels` mipmap levels that a
    // TextureFramebuffer draws into (undefined until then), read trilinearly; and a 2D table
    // from width x height x 4 floats, first row t = 0.
    static Texture halfFloatCube(int side, int levels);
    static Texture halfFloat2D(int width, int height, const float* rgba);

    GLuint id() const { return handle_.id(); }
    GLenum target() const { return target_; }
    // glActiveTexture(GL_TEXTURE0 + unit), then bind.
    void bind(GLuint unit) const;

private:
    Texture(GLenum target);
    static Texture image2D(GLint internalFormat, int width, int height, const std::uint8_t* rgba,
                           Wrap wrapS, Wrap wrapT, Filtering filtering);
    Handle<detail::deleteTexture> handle_;
    GLenum target_;
};

} // namespace shadelab::gl
