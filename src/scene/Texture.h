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

// A material's texture: the texel multiplies rd and ra (LIGHTING.md).
struct SurfaceTexture {
    std::shared_ptr<const Texture> texture; // empty: untextured
    glm::vec2 uvScale{1.0f};                // multiplies the uvs, so a ground repeats
    explicit operator bool() const { return texture != nullptr; }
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
