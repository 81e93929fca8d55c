// SPDX-License-Identifier: MIT
#include "gl/Texture.h"

#include <algorithm>
#include <stdexcept>

#include "gl/Capabilities.h"

// The enums of GL 4.6 and of the EXT/ARB extensions (the same values), which the 3.3 headers
// may not name.
#ifndef GL_TEXTURE_MAX_ANISOTROPY
#define GL_TEXTURE_MAX_ANISOTROPY 0x84FE
#endif
#ifndef GL_MAX_TEXTURE_MAX_ANISOTROPY
#define GL_MAX_TEXTURE_MAX_ANISOTROPY 0x84FF
#endif

namespace shadelab::gl {

void detail::deleteTexture(GLuint id) {
    glDeleteTextures(1, &id);
}

static GLuint createTexture() {
    GLuint id = 0;
    glGenTextures(1, &id);
    if (id == 0) {
        throw std::runtime_error("glGenTextures failed");
    }
    return id;
}

static GLint wrapMode(Wrap wrap) {
    switch (wrap) {
    case Wrap::Repeat:
        return GL_REPEAT;
    case Wrap::ClampToEdge:
        return GL_CLAMP_TO_EDGE;
    case Wrap::MirroredRepeat:
        return GL_MIRRORED_REPEAT;
    }
    return GL_REPEAT;
}

float maxAnisotropy() {
    if (!capabilities().anisotropicFiltering) {
        return 1.0f;
    }
#if defined(__EMSCRIPTEN__)
    return 1.0f;
#else
    if (epoxy_gl_version() < 46 && !epoxy_has_gl_extension("GL_ARB_texture_filter_anisotropic") &&
        !epoxy_has_gl_extension("GL_EXT_texture_filter_anisotropic")) {
        return 1.0f;
    }
    GLfloat most = 1.0f;
    glGetFloatv(GL_MAX_TEXTURE_MAX_ANISOTROPY, &most);
    return std::max(most, 1.0f);
#endif
}

// The min and mag filters of each Filter, and whether it reads mipmaps.
static void applyFiltering(const Filtering& filtering) {
    const bool nearest = filtering.filter == Filter::Nearest;
    const bool mipmapped =
        filtering.filter == Filter::Trilinear || filtering.filter == Filter::Anisotropic;
    if (mipmapped) {
        glGenerateMipmap(GL_TEXTURE_2D);
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER,
                    nearest     ? GL_NEAREST
                    : mipmapped ? GL_LINEAR_MIPMAP_LINEAR
                                : GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, nearest ? GL_NEAREST : GL_LINEAR);
    const float most = maxAnisotropy();
    if (filtering.filter == Filter::Anisotropic && most > 1.0f) {
        glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY,
                        std::clamp(filtering.anisotropy, 1.0f, most));
    }
}

Texture::Texture(GLenum target) : handle_(createTexture()), target_(target) {}

// glTexImage2D rather than immutable storage: glTexStorage2D is GL 4.2, and the 3.3 fallback
// context must load the same textures.
Texture Texture::srgb2D(int width, int height, const std::uint8_t* rgba, Wrap wrapS, Wrap wrapT,
                        Filtering filtering) {
    return image2D(GL_SRGB8_ALPHA8, width, height, rgba, wrapS, wrapT, filtering);
}

// Data maps are stored in 16 bits a channel, although their files hold 8: a driver may round
// a filtered RGBA8 texel back to 8 bits (llvmpipe does), and a normal rounded to 1/255 moves a
// sharp highlight by several 1/255 where neighbouring texels differ. Each 8-bit value k becomes
// k * 257 / 65535, which is k / 255 exactly, so only the filtering gains precision. WebGL2 has
// no 16-bit normalised format without an extension, so the page keeps RGBA8.
static GLint dataFormat() {
#if defined(__EMSCRIPTEN__)
    return GL_RGBA8;
#else
    return GL_RGBA16;
#endif
}

Texture Texture::linear2D(int width, int height, const std::uint8_t* rgba, Wrap wrapS, Wrap wrapT,
                          Filtering filtering) {
    return image2D(dataFormat(), width, height, rgba, wrapS, wrapT, filtering);
}

Texture Texture::image2D(GLint internalFormat, int width, int height, const std::uint8_t* rgba,
                         Wrap wrapS, Wrap wrapT, Filtering filtering) {
    // Made while a draw's other textures are bound (a material's maps): the active unit's
    // binding is put back afterwards, not left at 0, or that unit would sample nothing.
    GLint previous = 0;
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &previous);
    Texture texture(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, texture.id());
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, internalFormat, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 rgba);
    applyFiltering(filtering);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrapMode(wrapS));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrapMode(wrapT));
    glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(previous));
    return texture;
}

Texture Texture::srgbCube(int side, const std::array<const std::uint8_t*, 6>& faces) {
    Texture texture(GL_TEXTURE_CUBE_MAP);
    glBindTexture(GL_TEXTURE_CUBE_MAP, texture.id());
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (GLenum face = 0; face < 6; ++face) {
        glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, 0, GL_SRGB8_ALPHA8, side, side, 0,
                     GL_RGBA, GL_UNSIGNED_BYTE, faces[face]);
    }
    glGenerateMipmap(GL_TEXTURE_CUBE_MAP);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    for (GLenum axis : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R}) {
        glTexParameteri(GL_TEXTURE_CUBE_MAP, axis, GL_CLAMP_TO_EDGE);
    }
    glBindTexture(GL_TEXTURE_CUBE_MAP, 0);
    return texture;
}

Texture Texture::halfFloatCube(int side, int levels) {
    Texture texture(GL_TEXTURE_CUBE_MAP);
    glBindTexture(GL_TEXTURE_CUBE_MAP, texture.id());
    for (int level = 0; level < levels; ++level) {
        const int size = std::max(side >> level, 1);
        for (GLenum face = 0; face < 6; ++face) {
            glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, level, GL_RGBA16F, size, size, 0,
                         GL_RGBA, GL_HALF_FLOAT, nullptr);
        }
    }
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_BASE_LEVEL, 0);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAX_LEVEL, levels - 1);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER,
                    levels > 1 ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    for (GLenum axis : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R}) {
        glTexParameteri(GL_TEXTURE_CUBE_MAP, axis, GL_CLAMP_TO_EDGE);
    }
    glBindTexture(GL_TEXTURE_CUBE_MAP, 0);
    return texture;
}

Texture Texture::halfFloat2D(int width, int height, const float* rgba) {
    GLint previous = 0;
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &previous);
    Texture texture(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, texture.id());
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA16F, width, height, 0, GL_RGBA, GL_FLOAT, rgba);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(previous));
    return texture;
}

void Texture::bind(GLuint unit) const {
    glActiveTexture(GL_TEXTURE0 + unit);
    glBindTexture(target_, handle_.id());
}

} // namespace shadelab::gl
