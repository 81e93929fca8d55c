// SPDX-License-Identifier: MIT
#include "reference/TextureSampling.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/common.hpp>

namespace shadelab::reference {
namespace {

using Wrap = scene::TextureWrap;

// The GL specification's wrap of an integer texel index ("Texture Minification"): repeat is
// i mod size; mirror runs i mod 2·size forwards and then backwards.
int wrapIndex(int i, int size, Wrap wrap) {
    if (wrap == Wrap::Clamp) {
        return std::clamp(i, 0, size - 1);
    }
    const int period = wrap == Wrap::Mirror ? 2 * size : size;
    int m = i % period;
    m = m < 0 ? m + period : m;
    return m < size ? m : period - 1 - m;
}

// Colour images are sRGB-encoded; data maps (normal, roughness, occlusion) are read as stored,
// as GL's RGBA8 does: value / 255; so is alpha, which sRGB8_ALPHA8 never decodes (in all three
// channels). Decoded before filtering, as the GPU does.
enum class Decode { Srgb, Data, Alpha };

glm::dvec3 texel(const io::Image& image, int x, int row, Decode decode = Decode::Srgb) {
    const io::Rgba c = image.at(x, row);
    switch (decode) {
    case Decode::Data:
        return glm::dvec3(c.r, c.g, c.b) / 255.0;
    case Decode::Alpha:
        return glm::dvec3(c.a / 255.0);
    case Decode::Srgb:
        break;
    }
    return {srgbToLinear(c.r), srgbToLinear(c.g), srgbToLinear(c.b)};
}

// GL_LINEAR at texture coordinate (s, t) in [0, 1]: texel centres sit at (i + 0.5) / size.
// `topRowIsT0` says which image row holds t = 0: the top for cube faces, the bottom for 2D
// textures (whose rows go up bottom first).
glm::dvec3 bilinear(const io::Image& image, double s, double t, Wrap wrapS, Wrap wrapT,
                    bool topRowIsT0, Decode decode = Decode::Srgb) {
    const int w = image.width(), h = image.height();
    const double x = s * w - 0.5, y = t * h - 0.5;
    const double x0f = std::floor(x), y0f = std::floor(y);
    const double fx = x - x0f, fy = y - y0f;
    const int x0 = static_cast<int>(x0f), y0 = static_cast<int>(y0f);
    auto at = [&](int i, int j) {
        const int col = wrapIndex(i, w, wrapS);
        const int glRow = wrapIndex(j, h, wrapT);
        return texel(image, col, topRowIsT0 ? glRow : h - 1 - glRow, decode);
    };
    return (1 - fx) * (1 - fy) * at(x0, y0) + fx * (1 - fy) * at(x0 + 1, y0) +
           (1 - fx) * fy * at(x0, y0 + 1) + fx * fy * at(x0 + 1, y0 + 1);
}

// GL_NEAREST: the texel whose square holds (s, t), rows as in bilinear.
glm::dvec3 nearest(const io::Image& image, double s, double t, Wrap wrap, Decode decode) {
    const int w = image.width(), h = image.height();
    const int col = wrapIndex(static_cast<int>(std::floor(s * w)), w, wrap);
    const int glRow = wrapIndex(static_cast<int>(std::floor(t * h)), h, wrap);
    return texel(image, col, h - 1 - glRow, decode);
}

} // namespace

double srgbToLinear(std::uint8_t encoded) {
    const double c = encoded / 255.0;
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

namespace {

// A material's texture or map, decoded from sRGB or not.
glm::dvec3 sample2D(const io::Image& image, const glm::dvec2& uv, const scene::Sampling& sampling,
                    Decode decode) {
    if (sampling.filter == scene::TextureFilter::Nearest) {
        return nearest(image, uv.x, uv.y, sampling.wrap, decode);
    }
    // Magnified, linear, trilinear and anisotropic all read the base level bilinearly.
    return bilinear(image, uv.x, uv.y, sampling.wrap, sampling.wrap, false, decode);
}

} // namespace

glm::dvec3 sampleSurface(const io::Image& image, const glm::dvec2& uv,
                         const scene::Sampling& sampling) {
    return sample2D(image, uv, sampling, Decode::Srgb);
}

glm::dvec3 sampleData(const io::Image& image, const glm::dvec2& uv,
                      const scene::Sampling& sampling) {
    return sample2D(image, uv, sampling, Decode::Data);
}

double sampleAlpha(const io::Image& image, const glm::dvec2& uv, const scene::Sampling& sampling) {
    return sample2D(image, uv, sampling, Decode::Alpha).x;
}

glm::dvec3 sampleDome(const io::Image& image, const glm::dvec2& uv) {
    return bilinear(image, uv.x, uv.y, Wrap::Repeat, Wrap::Clamp, false);
}

glm::dvec3 sampleCube(const std::array<const io::Image*, 6>& faces, const glm::dvec3& d) {
    const glm::dvec3 a = glm::abs(d);
    int face = 0;
    double sc = 0, tc = 0, ma = 0;
    // The major axis, then the table of the GL specification ("Cube Map Texture Selection").
    if (a.x >= a.y && a.x >= a.z) {
        face = d.x > 0 ? 0 : 1;
        ma = a.x;
        sc = d.x > 0 ? -d.z : d.z;
        tc = -d.y;
    } else if (a.y >= a.z) {
        face = d.y > 0 ? 2 : 3;
        ma = a.y;
        sc = d.x;
        tc = d.y > 0 ? d.z : -d.z;
    } else {
        face = d.z > 0 ? 4 : 5;
        ma = a.z;
        sc = d.z > 0 ? d.x : -d.x;
        tc = -d.y;
    }
    const double s = 0.5 * (sc / ma + 1.0), t = 0.5 * (tc / ma + 1.0);
    return bilinear(*faces[static_cast<std::size_t>(face)], s, t, Wrap::Clamp, Wrap::Clamp, true);
}

glm::dvec3 skyColor(const scene::Sky& sky, const glm::dvec3& d) {
    switch (sky.kind) {
    case scene::Sky::Kind::Gradient: {
        const glm::dvec3 horizon(sky.horizon);
        return d.y >= 0 ? horizon + (glm::dvec3(sky.zenith) - horizon) * d.y
                        : horizon + (glm::dvec3(sky.nadir) - horizon) * (-d.y);
    }
    case scene::Sky::Kind::Cubemap: {
        std::array<const io::Image*, 6> faces{};
        for (std::size_t i = 0; i < 6; ++i) {
            faces[i] = &sky.faces[i]->image;
        }
        return sampleCube(faces, d);
    }
    case scene::Sky::Kind::Dome: {
        double u = std::atan2(d.x, d.z) / (2.0 * std::numbers::pi);
        u = u < 0 ? u + 1.0 : u;
        const double v = 1.0 - std::acos(std::clamp(d.y, -1.0, 1.0)) / std::numbers::pi;
        return sampleDome(sky.dome->image, {u, v});
    }
    }
    return glm::dvec3(0.0);
}

} // namespace shadelab::reference
