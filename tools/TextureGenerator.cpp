// SPDX-License-Identifier: MIT
#include "TextureGenerator.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace shadelab::tools {
namespace {

using glm::dvec3;
constexpr double pi = std::numbers::pi;

// A hash of a lattice point, in [0, 1): the seed of value noise. Integer mixing only, so the
// same on every machine.
double latticeValue(int x, int y, int seed) {
    std::uint32_t h = static_cast<std::uint32_t>(x) * 374761393u +
                      static_cast<std::uint32_t>(y) * 668265263u +
                      static_cast<std::uint32_t>(seed) * 2246822519u;
    h = (h ^ (h >> 13)) * 1274126177u;
    h ^= h >> 16;
    return (h & 0xFFFFFF) / static_cast<double>(0x1000000);
}

// Value noise with a smooth step between lattice points, periodic with `period` cells, so an
// image made of it tiles without a seam.
double periodicNoise(double x, double y, int period, int seed) {
    const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
    const double fx = x - x0, fy = y - y0;
    const double sx = fx * fx * (3 - 2 * fx), sy = fy * fy * (3 - 2 * fy);
    auto at = [&](int i, int j) {
        return latticeValue(((i % period) + period) % period, ((j % period) + period) % period,
                            seed);
    };
    const double top = at(x0, y0) + (at(x0 + 1, y0) - at(x0, y0)) * sx;
    const double bottom = at(x0, y0 + 1) + (at(x0 + 1, y0 + 1) - at(x0, y0 + 1)) * sx;
    return top + (bottom - top) * sy;
}

// Several octaves of it, in [0, 1], tileable over [0, 1)^2 in (u, v).
double fractal(double u, double v, int basePeriod, int octaves, int seed) {
    double sum = 0, weight = 0, amplitude = 1;
    int period = basePeriod;
    for (int i = 0; i < octaves; ++i) {
        sum += amplitude * periodicNoise(u * period, v * period, period, seed + i);
        weight += amplitude;
        amplitude *= 0.5;
        period *= 2;
    }
    return sum / weight;
}

std::uint8_t toByte(double linear) {
    const double c = std::clamp(linear, 0.0, 1.0);
    const double encoded = c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
    return static_cast<std::uint8_t>(std::lround(255.0 * encoded));
}

// An image of `width` x `height` whose pixel centres are shaded by `colorAt(u, v)`, linear
// RGB in, sRGB-encoded out; v = 1 is the top row, as uv (0, 0) is the bottom-left corner.
template <typename ColorAt> io::Image paint(int width, int height, const ColorAt& colorAt) {
    io::Image image(width, height);
    for (int row = 0; row < height; ++row) {
        for (int x = 0; x < width; ++x) {
            const double u = (x + 0.5) / width, v = 1.0 - (row + 0.5) / height;
            const dvec3 c = colorAt(u, v);
            image.set(x, row, {toByte(c.r), toByte(c.g), toByte(c.b), 255});
        }
    }
    return image;
}

dvec3 mixColor(const dvec3& a, const dvec3& b, double t) {
    return a + (b - a) * std::clamp(t, 0.0, 1.0);
}

dvec3 grass(double u, double v) {
    const double n = fractal(u, v, 8, 4, 11);
    const double blades = fractal(u, v, 32, 2, 23);
    return mixColor({0.05, 0.16, 0.03}, {0.22, 0.42, 0.08}, 0.3 + 0.9 * (n - 0.5) + 0.4 * blades);
}

dvec3 wood(double u, double v) {
    // Rings around a centre off the image, disturbed by noise, tileable through the noise only
    // in v; the rings themselves repeat every 1/8 of u.
    const double r = 8.0 * u + 1.2 * fractal(u, v, 4, 3, 5);
    const double ring = 0.5 + 0.5 * std::sin(2 * pi * r);
    const double grain = fractal(u, v, 16, 2, 9);
    return mixColor({0.18, 0.08, 0.03}, {0.48, 0.26, 0.11},
                    0.35 + 0.5 * ring + 0.3 * (grain - 0.5));
}

// Where (u, v) falls in the wall of 8 courses of 4 bricks, each course shifted by half a brick.
struct BrickCell {
    double x, y;   // brick units: x along the course, y the course's number plus its fraction
    double fx, fy; // the place within the brick, each in [0, 1)
    int row;
    bool mortar;
};

BrickCell brickAt(double u, double v) {
    const int rows = 8, columns = 4;
    const double y = v * rows;
    const int row = static_cast<int>(y);
    const double x = u * columns + (row % 2 == 0 ? 0.0 : 0.5);
    const double fx = x - std::floor(x), fy = y - row;
    return {x, y, fx, fy, row, fx < 0.04 || fx > 0.96 || fy < 0.08 || fy > 0.92};
}

dvec3 bricks(double u, double v) {
    const int columns = 4;
    const BrickCell cell = brickAt(u, v);
    const int row = cell.row;
    const double x = cell.x;
    if (cell.mortar) {
        return dvec3(0.35, 0.33, 0.3) * (0.8 + 0.3 * fractal(u, v, 32, 1, 3));
    }
    const double tone = latticeValue(static_cast<int>(std::floor(x)) % columns, row, 17);
    return mixColor({0.32, 0.07, 0.04}, {0.55, 0.18, 0.09}, tone) *
           (0.85 + 0.3 * fractal(u, v, 16, 2, 4));
}

// The wall's relief, in brick heights: mortar at 0, each brick's face at 1 with bevelled
// edges and a little pitting. Its slopes make bricks-normal.png.
double brickHeight(double u, double v) {
    const BrickCell cell = brickAt(u, v);
    if (cell.mortar) {
        return 0.1 * fractal(u, v, 32, 1, 3);
    }
    const double edge =
        std::min({cell.fx - 0.04, 0.96 - cell.fx, (cell.fy - 0.08) * 0.5, (0.92 - cell.fy) * 0.5});
    const double bevel = std::clamp(edge / 0.05, 0.0, 1.0);
    return 0.3 + 0.7 * bevel * bevel * (3 - 2 * bevel) + 0.08 * fractal(u, v, 32, 2, 7);
}

// The bark's relief: vertical furrows below v = 0.5; the leaves above are flat.
double barkHeight(double u, double v) {
    if (v >= 0.5) {
        return 0.0;
    }
    return 0.6 * fractal(u, v * 0.25, 16, 3, 31) + 0.4 * (0.5 + 0.5 * std::sin(2 * pi * 12 * u));
}

// A tangent-space normal map of `height` (OpenGL's +y up, docs/lighting.md "Maps"), from its
// central differences over one texel; data, so written as stored, not sRGB-encoded.
template <typename Height>
io::Image normalMap(int width, int height, double depth, const Height& heightAt) {
    io::Image image(width, height);
    const double du = 1.0 / width, dv = 1.0 / height;
    for (int row = 0; row < height; ++row) {
        for (int x = 0; x < width; ++x) {
            const double u = (x + 0.5) / width, v = 1.0 - (row + 0.5) / height;
            const double slopeU = (heightAt(u + du, v) - heightAt(u - du, v)) / (2 * du);
            const double slopeV = (heightAt(u, v + dv) - heightAt(u, v - dv)) / (2 * dv);
            const dvec3 n = glm::normalize(dvec3(-depth * slopeU, -depth * slopeV, 1.0));
            const auto byte = [](double c) {
                return static_cast<std::uint8_t>(std::lround(127.5 * (c + 1.0)));
            };
            image.set(x, row, {byte(n.x), byte(n.y), byte(n.z), 255});
        }
    }
    return image;
}

// A data map (a roughness map's red channel), written as stored.
template <typename ValueAt> io::Image dataMap(int width, int height, const ValueAt& valueAt) {
    io::Image image(width, height);
    for (int row = 0; row < height; ++row) {
        for (int x = 0; x < width; ++x) {
            const double u = (x + 0.5) / width, v = 1.0 - (row + 0.5) / height;
            const auto g =
                static_cast<std::uint8_t>(std::lround(255.0 * std::clamp(valueAt(u, v), 0.0, 1.0)));
            image.set(x, row, {g, g, g, 255});
        }
    }
    return image;
}

// The tree's and bush's atlas: bark below v = 0.5, leaves above (geometry/Plants.h).
dvec3 plant(double u, double v) {
    if (v < 0.5) {
        const double streaks = fractal(u, v * 0.25, 16, 3, 31);
        return mixColor({0.12, 0.07, 0.03}, {0.33, 0.2, 0.1}, streaks * 1.4 - 0.2);
    }
    const double leaves = fractal(u, v, 8, 4, 37);
    return mixColor({0.03, 0.14, 0.02}, {0.2, 0.45, 0.07}, leaves * 1.5 - 0.25);
}

// One leaf for alphaMode mask (docs/lighting.md, "Transparency"), at `along` its axis from
// the stalk (0) to the tip (1) and `across` it (0 on the midrib, 0.5 at the card's edge): the
// blade's colour with alpha 1, or alpha 0 around it, so the cut-out follows the blade at any
// alphaCutoff in (0, 1). Green with a paler midrib and veins.
io::Rgba leafTexel(double along, double across, double u, double v) {
    const double a = std::clamp((along - 0.08) / 0.88, 0.0, 1.0);
    const double halfWidth = 0.36 * std::pow(std::sin(3.14159265 * a), 0.8) * (1.0 - 0.35 * a);
    const bool blade = across < halfWidth && along > 0.08 && along < 0.96;
    const bool stalk = across < 0.02 && along <= 0.08;
    const bool vein = across < 0.015 || std::abs(std::fmod(along - across * 0.8, 0.12)) < 0.012;
    const dvec3 c =
        vein ? dvec3(0.3, 0.5, 0.12)
             : mixColor({0.05, 0.2, 0.03}, {0.18, 0.42, 0.06}, fractal(u, v, 8, 3, 41) * 1.4 - 0.2);
    return {toByte(c.r), toByte(c.g), toByte(c.b),
            static_cast<std::uint8_t>(blade || stalk ? 255 : 0)};
}

// A leaf card: the leaf upright, from the bottom edge's middle to the top.
io::Image leafCard(int side) {
    io::Image image(side, side);
    for (int row = 0; row < side; ++row) {
        for (int x = 0; x < side; ++x) {
            const double u = (x + 0.5) / side, v = 1.0 - (row + 0.5) / side;
            image.set(x, row, leafTexel(v, std::abs(u - 0.5), u, v));
        }
    }
    return image;
}

// The leaf-card trees' atlas (TreeDesc::leafCards): bark below v = 0.5 as in plant.png, and
// above it one leaf lying along u across the canopy band (geometry/Plants.h), clear elsewhere.
io::Image plantCards(int width, int height) {
    io::Image image = paint(width, height, plant);
    for (int row = 0; row < height / 2; ++row) {
        for (int x = 0; x < width; ++x) {
            const double u = (x + 0.5) / width, v = 1.0 - (row + 0.5) / height;
            // Across the band, as a share of the card's width (the band is 3/4 as high).
            const double w = (v - 9.0 / 16.0) / (6.0 / 16.0);
            image.set(x, row, leafTexel(u, std::abs(w - 0.5) * 0.75, u, v));
        }
    }
    return image;
}

// Planets, equirectangular (u around, v from the south pole to the north).
// Nine octaves: the finest has a period of 2 texels at 2048 across, so a close view of the
// coast shows detail rather than a magnified blur.
dvec3 earth(double u, double v) {
    const double land = fractal(u, v, 4, 9, 41);
    const double latitude = std::abs(v - 0.5) * 2;
    if (latitude > 0.85) {
        return {0.85, 0.88, 0.92};
    }
    if (land > 0.55) {
        return mixColor({0.1, 0.3, 0.05}, {0.45, 0.35, 0.15}, (land - 0.55) * 5);
    }
    return mixColor({0.01, 0.04, 0.2}, {0.03, 0.15, 0.4}, land * 1.6);
}

dvec3 mars(double u, double v) {
    const double n = fractal(u, v, 4, 5, 53);
    return mixColor({0.35, 0.09, 0.03}, {0.75, 0.35, 0.15}, n * 1.5 - 0.2);
}

dvec3 gasGiant(double u, double v) {
    const double swirl = fractal(u, v, 4, 3, 61);
    const double band = 0.5 + 0.5 * std::sin(v * 28.0 + 3.0 * swirl);
    return mixColor({0.55, 0.35, 0.18}, {0.92, 0.82, 0.62}, band);
}

dvec3 moon(double u, double v) {
    const double n = fractal(u, v, 8, 4, 71);
    return dvec3(0.25 + 0.45 * n);
}

dvec3 sun(double u, double v) {
    const double n = fractal(u, v, 8, 3, 81);
    return mixColor({1.0, 0.45, 0.05}, {1.0, 0.9, 0.4}, n * 1.4 - 0.1);
}

// The sky in unit direction d: a blue gradient, a sun low in the south-west, soft clouds.
dvec3 skyInDirection(const dvec3& d) {
    const double up = std::clamp(d.y, -1.0, 1.0);
    dvec3 color = up >= 0 ? mixColor({0.75, 0.82, 0.9}, {0.12, 0.3, 0.75}, std::pow(up, 0.6))
                          : mixColor({0.75, 0.82, 0.9}, {0.18, 0.2, 0.16}, std::pow(-up, 0.4));
    const dvec3 sunDirection = glm::normalize(dvec3(-0.5, 0.35, 0.8));
    const double toSun = glm::dot(d, sunDirection);
    color += dvec3(1.0, 0.85, 0.6) * (std::pow(std::max(toSun, 0.0), 400.0) * 4.0 +
                                      std::pow(std::max(toSun, 0.0), 12.0) * 0.25);
    if (up > 0.02) {
        // Clouds on a plane above: their texture coordinates are the ray's hit point.
        const double u = d.x / up * 0.15, v = d.z / up * 0.15;
        const double cloud =
            fractal(u - std::floor(u), v - std::floor(v), 4, 4, 91) * std::min(1.0, up * 6);
        color = mixColor(color, {0.95, 0.95, 0.97}, (cloud - 0.5) * 2.5);
    }
    return color;
}

dvec3 domeSky(double u, double v) {
    // The inverse of the sphere mapping: u = atan2(x, z) / 2 pi, v = 1 - acos(y) / pi.
    const double phi = 2 * pi * u, theta = pi * (1 - v);
    return skyInDirection(
        {std::sin(theta) * std::sin(phi), std::cos(theta), std::sin(theta) * std::cos(phi)});
}

// One cube-map face, as GL reads it: row 0 is t = 0 (the file's top row), and the face's
// (s, t) become a direction by GL's cube-map table, so the six faces meet without seams.
io::Image cubeFace(int face, int side) {
    io::Image image(side, side);
    for (int row = 0; row < side; ++row) {
        for (int x = 0; x < side; ++x) {
            const double sc = 2.0 * (x + 0.5) / side - 1.0, tc = 2.0 * (row + 0.5) / side - 1.0;
            dvec3 d;
            switch (face) {
            case 0:
                d = {1, -tc, -sc};
                break;
            case 1:
                d = {-1, -tc, sc};
                break;
            case 2:
                d = {sc, 1, tc};
                break;
            case 3:
                d = {sc, -1, -tc};
                break;
            case 4:
                d = {sc, -tc, 1};
                break;
            default:
                d = {-sc, -tc, -1};
                break;
            }
            const dvec3 c = skyInDirection(glm::normalize(d));
            image.set(x, row, {toByte(c.r), toByte(c.g), toByte(c.b), 255});
        }
    }
    return image;
}

} // namespace

const std::vector<GeneratedTexture>& generatedTextures() {
    static const std::vector<GeneratedTexture> textures = [] {
        std::vector<GeneratedTexture> list{
            {"textures/ground.png", [] { return paint(128, 128, grass); }},
            {"textures/wood.png", [] { return paint(128, 128, wood); }},
            {"textures/bricks.png", [] { return paint(128, 128, bricks); }},
            // A roughness map multiplies the model's own parameter (docs/lighting.md, "Maps"):
            // for the blinn bricks of the materials scene h, so the faces keep a third of it
            // and the mortar almost none.
            {"textures/bricks-normal.png", [] { return normalMap(128, 128, 0.02, brickHeight); }},
            {"textures/bricks-roughness.png",
             [] {
                 return dataMap(128, 128, [](double u, double v) {
                     return brickAt(u, v).mortar ? 0.05 : 0.25 + 0.2 * fractal(u, v, 16, 2, 5);
                 });
             }},
            {"textures/plant-normal.png", [] { return normalMap(64, 64, 0.015, barkHeight); }},
            {"textures/plant.png", [] { return paint(64, 64, plant); }},
            {"textures/leaf.png", [] { return leafCard(64); }},
            {"textures/plant-cards.png", [] { return plantCards(64, 128); }},
            {"textures/earth.png", [] { return paint(2048, 1024, earth); }},
            {"textures/mars.png", [] { return paint(128, 64, mars); }},
            {"textures/gas-giant.png", [] { return paint(128, 64, gasGiant); }},
            {"textures/moon.png", [] { return paint(64, 32, moon); }},
            {"textures/sun.png", [] { return paint(64, 32, sun); }},
            {"textures/sky-dome.png", [] { return paint(256, 128, domeSky); }},
        };
        const std::array<const char*, 6> faces{"px", "nx", "py", "ny", "pz", "nz"};
        for (int i = 0; i < 6; ++i) {
            list.push_back(
                {std::string("textures/sky-") + faces[static_cast<std::size_t>(i)] + ".png",
                 [i] { return cubeFace(i, 512); }});
        }
        return list;
    }();
    return textures;
}

} // namespace shadelab::tools
