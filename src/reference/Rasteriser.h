// SPDX-License-Identifier: MIT
#pragma once
// Which pixel centres a triangle covers, decided the way GL decides it: vertices in float,
// snapped to 1/256 pixel (8 subpixel bits), the top-left rule for a centre exactly on an edge,
// and perspective-correct barycentrics. Only then do pixels on an edge shared by two triangles
// go to the same triangle as on the GPU, which matters wherever the colour jumps there (flat
// shading, a cut-out, a blended layer). The caller decides what a covered pixel does: the
// opaque pass keeps the nearest, the blended pass composes every one (ReferenceRenderer.cpp,
// BlendLayers.cpp).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "reference/TriangleBvh.h"

namespace shadelab::reference {

// A ray through a pixel centre, from the near plane.
struct PixelRay {
    glm::dvec3 origin, direction;
};

// A vertex in GL window coordinates (y up), as the rasteriser sees it.
struct ScreenVertex {
    double x = 0, y = 0; // snapped to 1/256 pixel
    double depth = 0;    // window z in [0, 1]
    double inverseW = 0; // for perspective-correct interpolation
    bool inFront = false;
};

ScreenVertex toWindow(const glm::vec4& clip, int width, int height);

// One covered pixel centre.
struct Fragment {
    std::size_t pixel = 0;       // row-major, row 0 at the top (PNG order)
    double depth = 0;            // window depth
    glm::dvec3 barycentric{0.0}; // perspective-correct, in the triangle's vertex order
    // Pixels from the centre to the nearest edge of its triangle, where the GPU may have
    // clipped that triangle; infinite otherwise.
    double edgeDistance = std::numeric_limits<double>::infinity();
};

namespace detail {
// The top-left rule in GL's y-up window space, for an edge a->b of a counter-clockwise
// triangle: left edges run downwards, top edges run leftwards.
inline bool ownsEdge(const ScreenVertex& a, const ScreenVertex& b) {
    const double dx = b.x - a.x, dy = b.y - a.y;
    return dy < 0.0 || (dy == 0.0 && dx < 0.0);
}
} // namespace detail

// Calls take(const Fragment&) for every pixel centre that triangle v (all three in front of
// the eye) covers.
template <typename Take>
void rasterise(const ScreenVertex* const v[3], int width, int height, Take&& take) {
    const double area =
        (v[1]->x - v[0]->x) * (v[2]->y - v[0]->y) - (v[2]->x - v[0]->x) * (v[1]->y - v[0]->y);
    if (area == 0.0) {
        return; // no pixel centre is strictly inside a degenerate triangle
    }
    // Walk the corners counter-clockwise; `corner[k]` keeps each corner's original index.
    const int corner[3] = {0, area > 0 ? 1 : 2, area > 0 ? 2 : 1};
    const ScreenVertex* c[3] = {v[corner[0]], v[corner[1]], v[corner[2]]};
    const double signedArea = std::abs(area);
    const double minX = std::min({c[0]->x, c[1]->x, c[2]->x});
    const double maxX = std::max({c[0]->x, c[1]->x, c[2]->x});
    const double minY = std::min({c[0]->y, c[1]->y, c[2]->y});
    const double maxY = std::max({c[0]->y, c[1]->y, c[2]->y});
    const int x0 = std::max(0, static_cast<int>(std::floor(minX - 0.5)));
    const int x1 = std::min(width - 1, static_cast<int>(std::ceil(maxX - 0.5)));
    const int y0 = std::max(0, static_cast<int>(std::floor(minY - 0.5)));
    const int y1 = std::min(height - 1, static_cast<int>(std::ceil(maxY - 0.5)));
    const bool owns[3] = {detail::ownsEdge(*c[1], *c[2]), detail::ownsEdge(*c[2], *c[0]),
                          detail::ownsEdge(*c[0], *c[1])};
    // A triangle reaching outside the viewport is clipped by the GPU, whose new corners are
    // rounded floats; only such triangles' edges can move, so only they record a distance.
    bool mayBeClipped = false;
    for (const ScreenVertex* corner3 : c) {
        mayBeClipped = mayBeClipped || corner3->x < 0 || corner3->y < 0 || corner3->x > width ||
                       corner3->y > height || corner3->depth < 0 || corner3->depth > 1;
    }
    for (int yUp = y0; yUp <= y1; ++yUp) {
        const double py = yUp + 0.5;
        for (int x = x0; x <= x1; ++x) {
            const double px = x + 0.5;
            double lambda[3], nearestEdge = std::numeric_limits<double>::infinity();
            bool inside = true;
            for (int k = 0; k < 3 && inside; ++k) {
                // Edge opposite corner k; positive inside a counter-clockwise triangle.
                const ScreenVertex& a = *c[(k + 1) % 3];
                const ScreenVertex& b = *c[(k + 2) % 3];
                const double e = (b.x - a.x) * (py - a.y) - (b.y - a.y) * (px - a.x);
                inside = e > 0.0 || (e == 0.0 && owns[k]);
                lambda[k] = e / signedArea;
                if (mayBeClipped) {
                    nearestEdge = std::min(nearestEdge, e / std::hypot(b.x - a.x, b.y - a.y));
                }
            }
            if (!inside) {
                continue;
            }
            Fragment f;
            f.depth = lambda[0] * c[0]->depth + lambda[1] * c[1]->depth + lambda[2] * c[2]->depth;
            f.pixel = static_cast<std::size_t>((height - 1 - yUp) * width + x);
            // Screen-space weights made perspective-correct, then put back in vertex order.
            double perspective[3], sum = 0.0;
            for (int k = 0; k < 3; ++k) {
                perspective[k] = lambda[k] * c[k]->inverseW;
                sum += perspective[k];
            }
            for (int k = 0; k < 3; ++k) {
                f.barycentric[corner[k]] = perspective[k] / sum;
            }
            f.edgeDistance = nearestEdge;
            take(f);
        }
    }
}

// A triangle reaching behind the eye would need clipping; its pixels are found by rays
// instead, one through each pixel centre (rayThrough(px, py) gives {origin, direction}), hits
// in front of the ray's origin only. Their edges count as far (edgeDistance 1), since no
// clipper of ours could predict the GPU's there.
template <typename RayThrough, typename Take>
void castRays(const RayThrough& rayThrough, const WorldTriangle& triangle,
              const glm::dmat4& viewProjection, int width, int height, Take&& take) {
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            const auto ray = rayThrough(x + 0.5, y + 0.5);
            double t = 0.0;
            Fragment f;
            if (!intersectTriangle(ray.origin, ray.direction, triangle, t, f.barycentric) ||
                !(t > 0.0)) {
                continue;
            }
            // Window depth, as rasterised triangles are compared.
            const glm::dvec3 p = f.barycentric[0] * triangle.p0 + f.barycentric[1] * triangle.p1 +
                                 f.barycentric[2] * triangle.p2;
            const glm::dvec4 clip = viewProjection * glm::dvec4(p, 1.0);
            f.depth = 0.5 * (clip.z / clip.w + 1.0);
            f.pixel = static_cast<std::size_t>(y * width + x);
            f.edgeDistance = 1.0;
            take(f);
        }
    }
}

} // namespace shadelab::reference
