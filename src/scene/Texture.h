// SPDX-License-Identifier: MIT
#pragma once
// Textures and the sky as scene data: decoded images, no GL. The renderer turns each Texture
// into one GL texture object, however many materials share it; the CPU reference samples the
// same pixels.

#include <array>
#include <memory>
#include <optional>
#include <string>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "io/Image.h"

namespace shadelab::scene {

// An image as the file holds it: 8-bit sRGB-encoded RGBA, row 0 the top of the picture.
// uv (0, 0) is its bottom-left corner (SCENE_FORMAT.md, Texture coordinates).
struct Texture {
    std::string label; // the file as the scene names it, or "checker 8x8", for messages and the UI
    io::Image image;
};

// How a texture is looked up (a texture's "filter", "anisotropy" and "wrap" in the scene file).
// Nearest takes the one texel under the sample; linear blends the four nearest of the full
// image; trilinear also blends between mipmap levels, so a minified texture is averaged
// instead of aliased; anisotropic takes up to `anisotropy` trilinear samples along the
// footprint's long axis, so a ground at a grazing angle stays sharp without moire.
enum class TextureFilter { Nearest, Linear, Trilinear, Anisotropic };
// Beyond [0, 1]: the image repeats, its edge texels stretch, or every other copy is mirrored.
enum class TextureWrap { Repeat, Clamp, Mirror };
struct Sampling {
    TextureFilter filter = TextureFilter::Trilinear;
    TextureWrap wrap = TextureWrap::Repeat;
    float anisotropy = 16.0f; // anisotropic only, in [1, 16]; the driver's limit caps it
    auto operator<=>(const Sampling&) const = default;
};
// "nearest", "linear", ..., and "repeat", "clamp", "mirror": the names the scene file uses.
const char* filterName(TextureFilter filter);
const char* wrapName(TextureWrap wrap);

// A material's texture: the texel multiplies rd and ra (LIGHTING.md).
struct SurfaceTexture {
    std::shared_ptr<const Texture> texture; // empty: untextured
    glm::vec2 uvScale{1.0f};                // multiplies the uvs, so a ground repeats
    Sampling sampling;
    explicit operator bool() const { return texture != nullptr; }
    bool operator==(const SurfaceTexture&) const = default;
};

// A material's maps beside its colour texture (docs/lighting.md, "Maps"). Each is optional and
// has its own sampling; all take the material's uvScale. Colour maps (specular, emissive) are
// sRGB-encoded like the texture; data maps (normal, roughness, occlusion) are read as stored.
struct SurfaceMaps {
    SurfaceTexture normal;    // tangent space, OpenGL's +y: rgb = (n + 1) / 2
    SurfaceTexture specular;  // rgb multiplies rs (f0 for cook-torrance)
    SurfaceTexture roughness; // red multiplies the model's own parameter (h, roughness, ...)
    SurfaceTexture emissive;  // rgb multiplies the material's emissive colour
    SurfaceTexture occlusion; // red multiplies the ambient term
    bool any() const { return normal || specular || roughness || emissive || occlusion; }
    bool operator==(const SurfaceMaps&) const = default;
};

// The procedural checker of SCENE_FORMAT.md. It is made into an image with this many texels
// per square, so that it is filtered exactly like a file texture would be.
struct CheckerDesc {
    glm::ivec2 squares{8, 8};
    std::array<glm::vec3, 2> colors{glm::vec3(1.0f), glm::vec3(0.0f)}; // linear RGB
    int texelsPerSquare = 8;
};
std::shared_ptr<const Texture> makeChecker(const CheckerDesc& desc);

// What is drawn where no object is, instead of the background; it lies at infinity.
struct Sky {
    enum class Kind { Gradient, Cubemap, Dome };
    Kind kind = Kind::Gradient;
    glm::vec3 zenith{0.1f, 0.3f, 0.8f}; // gradient: straight up
    glm::vec3 horizon{0.8f, 0.85f, 0.9f};
    glm::vec3 nadir{0.2f, 0.2f, 0.2f}; // straight down
    // cubemap: +x, -x, +y, -y, +z, -z, GL's order and conventions; each square, all one size
    std::array<std::shared_ptr<const Texture>, 6> faces;
    std::shared_ptr<const Texture> dome; // dome: one equirectangular image
};

// "gradient", "cubemap" or "dome", as the scene file names it.
const char* skyKindName(Sky::Kind kind);

} // namespace shadelab::scene
