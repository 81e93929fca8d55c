// SPDX-License-Identifier: MIT
#include "scene/Texture.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace shadelab::scene {
namespace {

// The sRGB transfer function, so the image holds what a PNG of the same colours would.
std::uint8_t encodeSrgb(float linear) {
    const double c = std::clamp(static_cast<double>(linear), 0.0, 1.0);
    const double encoded = c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
    return static_cast<std::uint8_t>(std::lround(255.0 * encoded));
}

} // namespace

std::shared_ptr<const Texture> makeChecker(const CheckerDesc& desc) {
    const int width = desc.squares.x * desc.texelsPerSquare;
    const int height = desc.squares.y * desc.texelsPerSquare;
    Texture texture{"checker " + std::to_string(desc.squares.x) + "x" +
                        std::to_string(desc.squares.y),
                    io::Image(width, height)};
    std::array<io::Rgba, 2> colors;
    for (std::size_t i = 0; i < 2; ++i) {
        colors[i] = {encodeSrgb(desc.colors[i].r), encodeSrgb(desc.colors[i].g),
                     encodeSrgb(desc.colors[i].b), 255};
    }
    for (int row = 0; row < height; ++row) {
        // Rows run top-down and v upwards: texel row `row` covers v of the square counted
        // from the bottom, (height - 1 - row) / texelsPerSquare.
        const int squareV = (height - 1 - row) / desc.texelsPerSquare;
        for (int x = 0; x < width; ++x) {
            const int squareU = x / desc.texelsPerSquare;
            texture.image.set(x, row, colors[static_cast<std::size_t>((squareU + squareV) % 2)]);
        }
    }
    return std::make_shared<const Texture>(std::move(texture));
}

const char* filterName(TextureFilter filter) {
    switch (filter) {
    case TextureFilter::Nearest:
        return "nearest";
    case TextureFilter::Linear:
        return "linear";
    case TextureFilter::Trilinear:
        return "trilinear";
    case TextureFilter::Anisotropic:
        return "anisotropic";
    }
    return "trilinear";
}

const char* wrapName(TextureWrap wrap) {
    switch (wrap) {
    case TextureWrap::Repeat:
        return "repeat";
    case TextureWrap::Clamp:
        return "clamp";
    case TextureWrap::Mirror:
        return "mirror";
    }
    return "repeat";
}

const char* skyKindName(Sky::Kind kind) {
    switch (kind) {
    case Sky::Kind::Gradient:
        return "gradient";
    case Sky::Kind::Cubemap:
        return "cubemap";
    case Sky::Kind::Dome:
        return "dome";
    }
    return "gradient";
}

} // namespace shadelab::scene
