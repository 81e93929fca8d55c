// SPDX-License-Identifier: MIT
// The teapot: Newell's 32 bicubic Bezier patches, each evaluated on an (n+1) x (n+1) grid.

#include <algorithm>
#include <array>
#include <stdexcept>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "geometry/Meshes.h"
#include "geometry/TeapotPatches.h"

namespace shadelab::geometry {
namespace {

using Grid = std::array<std::array<glm::dvec3, 4>, 4>; // [row][column]

// Newell's data is z up; ours is y up. (x, y, z) -> (x, z, -y) is a rotation about x, so it
// keeps the handedness of every patch, and leaves the spout at +x.
glm::dvec3 yUp(const std::array<float, 3>& p, double mirrorX, double mirrorY) {
    return {mirrorX * p[0], p[2], -mirrorY * p[1]};
}

// Every copy of every patch, y up, before scaling. The data's patches are all wound one way:
// dP/du x dP/dv (u along a row, v down the rows) points out of the pot. A mirror image turns
// that inwards, so a copy mirrored in one axis reverses its rows, and the copy mirrored in both
// (a half turn) keeps them.
std::vector<Grid> allPatches() {
    std::vector<Grid> out;
    const auto points = teapot::controlPoints();
    for (const teapot::Patch& patch : teapot::patches()) {
        const std::vector<std::array<double, 2>> mirrors =
            patch.quarter ? std::vector<std::array<double, 2>>{{1, 1}, {1, -1}, {-1, 1}, {-1, -1}}
                          : std::vector<std::array<double, 2>>{{1, 1}, {1, -1}};
        for (const auto& [mx, my] : mirrors) {
            const bool reverse = mx * my < 0.0;
            Grid grid;
            for (int row = 0; row < 4; ++row) {
                for (int column = 0; column < 4; ++column) {
                    const int source = reverse ? 3 - column : column;
                    const int index = patch.points[static_cast<std::size_t>(row * 4 + source)];
                    grid[row][column] = yUp(points[static_cast<std::size_t>(index)], mx, my);
                }
            }
            out.push_back(grid);
        }
    }
    return out;
}

// The cubic Bernstein polynomials at t, and their derivatives.
std::array<double, 4> bernstein(double t) {
    const double s = 1.0 - t;
    return {s * s * s, 3.0 * s * s * t, 3.0 * s * t * t, t * t * t};
}
std::array<double, 4> bernsteinDerivative(double t) {
    const double s = 1.0 - t;
    return {-3.0 * s * s, 3.0 * s * s - 6.0 * s * t, 6.0 * s * t - 3.0 * t * t, 3.0 * t * t};
}

struct Sample {
    glm::dvec3 position, du, dv;
};
Sample evaluate(const Grid& g, double u, double v) {
    const auto bu = bernstein(u), bv = bernstein(v);
    const auto du = bernsteinDerivative(u), dv = bernsteinDerivative(v);
    Sample s{glm::dvec3(0.0), glm::dvec3(0.0), glm::dvec3(0.0)};
    for (std::size_t row = 0; row < 4; ++row) {
        for (std::size_t column = 0; column < 4; ++column) {
            const glm::dvec3& p = g[row][column];
            s.position += bv[row] * bu[column] * p;
            s.du += bv[row] * du[column] * p;
            s.dv += dv[row] * bu[column] * p;
        }
    }
    return s;
}

glm::dvec3 normalAt(const Grid& g, double u, double v) {
    glm::dvec3 n = glm::cross(evaluate(g, u, v).du, evaluate(g, u, v).dv);
    // Where a row of control points is one point (the knob's top, the bottom's centre), dP/du
    // vanishes and the cross product with it. The normal there is the limit of its
    // neighbours': step a little towards the patch's middle until the surface is regular.
    for (double step = 1e-4; glm::length(n) < 1e-9 && step < 0.5; step *= 4.0) {
        const Sample s = evaluate(g, u + (0.5 - u) * step, v + (0.5 - v) * step);
        n = glm::cross(s.du, s.dv);
    }
    return glm::normalize(n);
}

} // namespace

MeshData makeTeapot(const TeapotDesc& desc) {
    // At 1, the spout's tip patches would be two flat lines (their corners are collinear).
    if (desc.tessellation < 2) {
        throw std::invalid_argument("teapot needs tessellation >= 2");
    }
    const std::vector<Grid> grids = allPatches();
    // The surface lies inside the hull of its control points, so their box bounds it.
    glm::dvec3 low(1e300), high(-1e300);
    for (const Grid& g : grids) {
        for (const auto& row : g) {
            for (const glm::dvec3& p : row) {
                low = glm::min(low, p);
                high = glm::max(high, p);
            }
        }
    }
    const glm::dvec3 centre = 0.5 * (low + high);
    const glm::dvec3 extent = high - low;
    const double scale = 2.0 / std::max({extent.x, extent.y, extent.z});

    const int n = desc.tessellation;
    MeshData mesh;
    for (const Grid& g : grids) {
        const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
        for (int j = 0; j <= n; ++j) {
            for (int i = 0; i <= n; ++i) {
                const double u = static_cast<double>(i) / n, v = static_cast<double>(j) / n;
                Vertex vertex;
                vertex.position = glm::vec3((evaluate(g, u, v).position - centre) * scale);
                vertex.normal = glm::vec3(normalAt(g, u, v));
                // v runs down the body's rows; turning the image half round puts it upright
                // there without mirroring it.
                vertex.uv = {static_cast<float>(1.0 - u), static_cast<float>(1.0 - v)};
                mesh.vertices.push_back(vertex);
            }
        }
        auto index = [&](int i, int j) {
            return base + static_cast<std::uint32_t>(j * (n + 1) + i);
        };
        auto addIfRegular = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
            const glm::vec3 pa = mesh.vertices[a].position;
            const glm::vec3 face =
                glm::cross(mesh.vertices[b].position - pa, mesh.vertices[c].position - pa);
            // Only the collapsed rows give such triangles; real ones are far larger even at
            // the highest tessellation.
            if (glm::length(face) > 1e-10f) {
                mesh.indices.insert(mesh.indices.end(), {a, b, c});
            }
        };
        for (int j = 0; j < n; ++j) {
            for (int i = 0; i < n; ++i) {
                const std::uint32_t a = index(i, j), b = index(i + 1, j);
                const std::uint32_t c = index(i + 1, j + 1), d = index(i, j + 1);
                addIfRegular(a, b, c);
                addIfRegular(a, c, d);
            }
        }
    }
    computeTangentsFromUvs(mesh);
    return mesh;
}

} // namespace shadelab::geometry
