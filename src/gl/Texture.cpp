#include "gl/Texture.h"

#include <stdexcept>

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
    return wrap == Wrap::Repeat ? GL_REPEAT : GL_CLAMP_TO_EDGE;
}

Texture::Texture(GLenum target) : handle_(createTexture()), target_(target) {}

// glTexImage2D rather than immutable storage: glTexStorage2D is GL 4.2, and the 3.3 fallback
// context must load the same textures.
Texture Texture::srgb2D(int width, int height, const std::uint8_t* rgba, Wrap wrapS, Wrap wrapT) {
    Texture texture(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, texture.id());
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_SRGB8_ALPHA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 rgba);
    glGenerateMipmap(GL_TEXTURE_2D);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrapMode(wrapS));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrapMode(wrapT));
    glBindTexture(GL_TEXTURE_2D, 0);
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

void Texture::bind(GLuint unit) const {
    glActiveTexture(GL_TEXTURE0 + unit);
    glBindTexture(target_, handle_.id());
}

} // namespace shadelab::gl
