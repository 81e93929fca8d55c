// SPDX-License-Identifier: MIT
// Ear clipping by coverage: for simple polygons, convex and concave, every sample point inside
// the polygon lies in exactly one triangle and every point outside in none, and the triangles'
// areas add up to the polygon's. Hostile polygons (self-crossing, 65 536 corners) end in time.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "geometry/PolygonTriangulation.h"

namespace shadelab::geometry {
namespace {

using Polygon = std::vector<glm::vec3>;

// Points in the z = 0 plane (x, y), or rotated out of it by `tilt` about the x axis.
Polygon polygon(const std::vector<glm::vec2>& points, float tilt = 0.0f) {
    Polygon out;
    for (const glm::vec2& p : points) {
        out.emplace_back(p.x, p.y * std::cos(tilt), p.y * std::sin(tilt));
    }
    return out;
}

double shoelace(const std::vector<glm::vec2>& p) {
    double twice = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const glm::vec2& a = p[i];
        const glm::vec2& b = p[(i + 1) % p.size()];
        twice += static_cast<double>(a.x) * b.y - static_cast<double>(b.x) * a.y;
    }
    return twice / 2.0;
}

double cross2(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) {
    return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

bool insidePolygon(const std::vector<glm::vec2>& p, glm::dvec2 q) {
    bool inside = false; // even-odd ray casting
    for (std::size_t i = 0, j = p.size() - 1; i < p.size(); j = i++) {
        const glm::dvec2 a(p[i]), b(p[j]);
        if ((a.y > q.y) != (b.y > q.y) && q.x < (b.x - a.x) * (q.y - a.y) / (b.y - a.y) + a.x) {
            inside = !inside;
        }
    }
    return inside;
}

// Every triangle winds the polygon's way, the areas add up, and a 97 x 89 grid of sample
// points (off every vertex) is covered once inside and never outside.
void expectCovers(const std::vector<glm::vec2>& points) {
    const PolygonTriangles result = triangulatePolygon(polygon(points));
    ASSERT_EQ(result.corners.size() % 3, 0u);
    EXPECT_TRUE(result.exact);
    EXPECT_LE(result.corners.size() / 3, points.size() - 2);
    double area = 0.0;
    for (std::size_t t = 0; t < result.corners.size(); t += 3) {
        const double a = cross2(points[result.corners[t]], points[result.corners[t + 1]],
                                points[result.corners[t + 2]]) /
                         2.0;
        EXPECT_GE(a, 0.0) << "triangle " << t / 3 << " is wound against the polygon";
        area += a;
    }
    const double expected = shoelace(points);
    EXPECT_NEAR(area, expected, 1e-6 * std::abs(expected));
    glm::dvec2 low(1e30), high(-1e30);
    for (const glm::vec2& p : points) {
        low = glm::min(low, glm::dvec2(p));
        high = glm::max(high, glm::dvec2(p));
    }
    int wrong = 0;
    for (int y = 0; y < 89; ++y) {
        for (int x = 0; x < 97; ++x) {
            const glm::dvec2 q =
                low + (high - low) * glm::dvec2((x + 0.5123) / 97, (y + 0.4871) / 89);
            int covered = 0;
            for (std::size_t t = 0; t < result.corners.size(); t += 3) {
                const glm::dvec2 a(points[result.corners[t]]), b(points[result.corners[t + 1]]),
                    c(points[result.corners[t + 2]]);
                covered += cross2(a, b, q) > 0 && cross2(b, c, q) > 0 && cross2(c, a, q) > 0;
            }
            wrong += covered != (insidePolygon(points, q) ? 1 : 0);
        }
    }
    EXPECT_EQ(wrong, 0) << "sample points covered other than once inside, never outside";
}

std::vector<glm::vec2> star(int points, float inner) {
    std::vector<glm::vec2> out;
    for (int i = 0; i < 2 * points; ++i) {
        const float r = i % 2 == 0 ? 1.0f : inner;
        const float a = static_cast<float>(i) * 3.14159265f / static_cast<float>(points);
        out.emplace_back(r * std::cos(a), r * std::sin(a));
    }
    return out;
}

// A comb: `teeth` thin teeth up from a bar, 4 corners a tooth; every other corner is reflex.
std::vector<glm::vec2> comb(int teeth) {
    std::vector<glm::vec2> out{{0.0f, 0.0f}};
    const float w = 1.0f / static_cast<float>(teeth);
    for (int i = teeth - 1; i >= 0; --i) {
        const float x = static_cast<float>(i) * w;
        out.emplace_back(x + w, 1.0f);
        out.emplace_back(x + 0.5f * w, 1.0f);
        out.emplace_back(x + 0.5f * w, 0.1f);
        out.emplace_back(x, 0.1f);
    }
    out.front() = {1.0f, 0.0f};
    out.emplace_back(0.0f, 0.0f);
    return out;
}

TEST(Triangulation, ConvexPolygonsAreCovered) {
    expectCovers({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
    std::vector<glm::vec2> circle;
    for (int i = 0; i < 100; ++i) {
        circle.emplace_back(std::cos(i * 0.0628318f), std::sin(i * 0.0628318f));
    }
    expectCovers(circle);
}

TEST(Triangulation, ConcavePolygonsAreCovered) {
    // The 7-gon of the quirk files (scripts/make-obj-quirks.py): an arrow with a notch.
    expectCovers({{0, 0}, {4, 0}, {4, 3}, {2, 1}, {0, 3}, {1, 1.5f}, {-1, 1.5f}});
    expectCovers(star(50, 0.6f)); // the 100-gon
    expectCovers(comb(20));
    expectCovers({{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}}); // a U
}

TEST(Triangulation, ATiltedPolygonKeepsItsWinding) {
    const std::vector<glm::vec2> arrow{{0, 0}, {4, 0}, {4, 3}, {2, 1}, {0, 3}};
    const Polygon tilted = polygon(arrow, 1.2f);
    const PolygonTriangles result = triangulatePolygon(tilted);
    ASSERT_EQ(result.corners.size(), 9u);
    const glm::vec3 normal(0.0f, -std::sin(1.2f), std::cos(1.2f));
    for (std::size_t t = 0; t < 9; t += 3) {
        const glm::vec3 n = glm::cross(tilted[result.corners[t + 1]] - tilted[result.corners[t]],
                                       tilted[result.corners[t + 2]] - tilted[result.corners[t]]);
        EXPECT_GT(glm::dot(n, normal), 0.0f);
    }
}

TEST(Triangulation, StraightCornersAndFlatPolygonsNeedNoArea) {
    // A square with a corner on each edge.
    expectCovers({{0, 0}, {1, 0}, {2, 0}, {2, 1}, {2, 2}, {1, 2}, {0, 2}, {0, 1}});
    // All corners on one line: a fan of triangles without area, which the loader drops.
    const PolygonTriangles line = triangulatePolygon(polygon({{0, 0}, {1, 0}, {2, 0}, {3, 0}}));
    EXPECT_EQ(line.corners.size(), 6u);
}

// The worst cases docs/security.md gives: 65 536 corners, as comb, star, and in random order
// (crossing itself everywhere, so the clipper falls back). Each must end quickly and give at
// most n - 2 triangles; the CTest case runs under a time bound too.
TEST(Triangulation, HostilePolygonsAtTheCapEndInLinearTime) {
    std::vector<glm::vec2> random;
    unsigned seed = 12345;
    for (int i = 0; i < 65536; ++i) {
        seed = seed * 1103515245u + 12345u;
        const float x = static_cast<float>(seed >> 8 & 0xFFFF);
        seed = seed * 1103515245u + 12345u;
        random.emplace_back(x, static_cast<float>(seed >> 8 & 0xFFFF));
    }
    const std::vector<std::vector<glm::vec2>> cases{comb(16383), star(32768, 0.5f), random};
    for (const auto& points : cases) {
        const auto start = std::chrono::steady_clock::now();
        const PolygonTriangles result = triangulatePolygon(polygon(points));
        const double ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                .count();
        std::printf("%zu corners: %zu triangles, exact %d, %.1f ms\n", points.size(),
                    result.corners.size() / 3, result.exact ? 1 : 0, ms);
        EXPECT_LE(result.corners.size() / 3, points.size() - 2);
        EXPECT_LT(ms, 2000.0);
    }
}

} // namespace
} // namespace shadelab::geometry
