// SPDX-License-Identifier: MIT
#include "geometry/MeshDistance.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace shadelab::geometry {
namespace {

// A uniform grid over one mesh's triangles: each cell lists the triangles whose bounding box
// meets it, so a nearest-triangle query visits rings of cells around the point and stops as
// soon as no farther ring can hold anything nearer. A few triangles a cell.
class TriangleGrid {
public:
    explicit TriangleGrid(const MeshData& mesh) : mesh_(mesh), seen_(mesh.triangleCount(), 0) {
        lo_ = glm::vec3(std::numeric_limits<float>::max());
        glm::vec3 hi(-std::numeric_limits<float>::max());
        for (const Vertex& v : mesh.vertices) {
            lo_ = glm::min(lo_, v.position);
            hi = glm::max(hi, v.position);
        }
        // Padded, so a flat mesh (a plane, a disc) still has a volume to divide.
        const glm::vec3 extent = hi - lo_;
        const float pad = 1e-3f * std::max({extent.x, extent.y, extent.z, 1e-6f});
        lo_ -= pad;
        const glm::vec3 size = extent + 2.0f * pad;
        const float cells = std::max(1.0f, static_cast<float>(mesh.triangleCount()) / 2.0f);
        cell_ = std::cbrt(size.x * size.y * size.z / cells);
        for (int axis = 0; axis < 3; ++axis) {
            dims_[axis] = std::clamp(static_cast<int>(std::ceil(size[axis] / cell_)), 1, 64);
        }
        cells_.resize(static_cast<std::size_t>(dims_[0]) * dims_[1] * dims_[2]);
        for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
            glm::vec3 tlo = corner(t, 0), thi = tlo;
            for (int k = 1; k < 3; ++k) {
                tlo = glm::min(tlo, corner(t, k));
                thi = glm::max(thi, corner(t, k));
            }
            const glm::ivec3 from = cellOf(tlo), to = cellOf(thi);
            for (int z = from.z; z <= to.z; ++z) {
                for (int y = from.y; y <= to.y; ++y) {
                    for (int x = from.x; x <= to.x; ++x) {
                        cells_[index(x, y, z)].push_back(static_cast<std::uint32_t>(t));
                    }
                }
            }
        }
    }

    float nearest(const glm::vec3& p) {
        ++stamp_;
        float best = std::numeric_limits<float>::infinity();
        const glm::ivec3 c = cellOf(p);
        const int rings = std::max({dims_[0], dims_[1], dims_[2]});
        for (int ring = 0; ring < rings; ++ring) {
            // Whatever is still unvisited lies in cells at least `ring` cells away.
            if (best <= static_cast<float>(ring - 1) * cell_) {
                break;
            }
            visitRing(p, c, ring, best);
        }
        return best;
    }

private:
    glm::vec3 corner(std::size_t t, int k) const {
        return mesh_.vertices[mesh_.indices[3 * t + static_cast<std::size_t>(k)]].position;
    }
    glm::ivec3 cellOf(const glm::vec3& p) const {
        glm::ivec3 c;
        for (int axis = 0; axis < 3; ++axis) {
            c[axis] = std::clamp(static_cast<int>(std::floor((p[axis] - lo_[axis]) / cell_)), 0,
                                 dims_[axis] - 1);
        }
        return c;
    }
    std::size_t index(int x, int y, int z) const {
        return (static_cast<std::size_t>(z) * dims_[1] + y) * dims_[0] + x;
    }
    // The cells whose Chebyshev distance from c is exactly `ring`.
    void visitRing(const glm::vec3& p, const glm::ivec3& c, int ring, float& best) {
        for (int z = c.z - ring; z <= c.z + ring; ++z) {
            for (int y = c.y - ring; y <= c.y + ring; ++y) {
                for (int x = c.x - ring; x <= c.x + ring; ++x) {
                    const bool onRing =
                        std::max({std::abs(x - c.x), std::abs(y - c.y), std::abs(z - c.z)}) == ring;
                    if (!onRing || x < 0 || y < 0 || z < 0 || x >= dims_[0] || y >= dims_[1] ||
                        z >= dims_[2]) {
                        continue;
                    }
                    for (const std::uint32_t t : cells_[index(x, y, z)]) {
                        if (seen_[t] == stamp_) {
                            continue;
                        }
                        seen_[t] = stamp_;
                        best = std::min(best, pointTriangleDistance(p, corner(t, 0), corner(t, 1),
                                                                    corner(t, 2)));
                    }
                }
            }
        }
    }

    const MeshData& mesh_;
    glm::vec3 lo_{0.0f};
    float cell_ = 1.0f;
    int dims_[3] = {1, 1, 1};
    std::vector<std::vector<std::uint32_t>> cells_;
    std::vector<std::uint32_t> seen_; // the query that last visited each triangle
    std::uint32_t stamp_ = 0;
};

// The largest distance from the samples of `from` (its vertices and triangle centres) to `to`.
float oneWay(const MeshData& from, const MeshData& to) {
    TriangleGrid grid(to);
    float largest = 0.0f;
    for (const Vertex& v : from.vertices) {
        largest = std::max(largest, grid.nearest(v.position));
    }
    for (std::size_t t = 0; t < from.triangleCount(); ++t) {
        glm::vec3 centre(0.0f);
        for (std::size_t k = 0; k < 3; ++k) {
            centre += from.vertices[from.indices[3 * t + k]].position;
        }
        largest = std::max(largest, grid.nearest(centre / 3.0f));
    }
    return largest;
}

} // namespace

// Ericson, Real-Time Collision Detection 5.1.5: the nearest point by the Voronoi region of
// the triangle that p falls in.
float pointTriangleDistance(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b,
                            const glm::vec3& c) {
    const glm::vec3 ab = b - a, ac = c - a, ap = p - a;
    const float d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
    if (d1 <= 0.0f && d2 <= 0.0f) {
        return glm::length(ap);
    }
    const glm::vec3 bp = p - b;
    const float d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
    if (d3 >= 0.0f && d4 <= d3) {
        return glm::length(bp);
    }
    const float vc = d1 * d4 - d3 * d2;
    if (vc <= 0.0f && d1 >= 0.0f && d3 <= 0.0f) {
        return glm::length(p - (a + d1 / (d1 - d3) * ab));
    }
    const glm::vec3 cp = p - c;
    const float d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
    if (d6 >= 0.0f && d5 <= d6) {
        return glm::length(cp);
    }
    const float vb = d5 * d2 - d1 * d6;
    if (vb <= 0.0f && d2 >= 0.0f && d6 <= 0.0f) {
        return glm::length(p - (a + d2 / (d2 - d6) * ac));
    }
    const float va = d3 * d6 - d5 * d4;
    if (va <= 0.0f && d4 - d3 >= 0.0f && d5 - d6 >= 0.0f) {
        return glm::length(p - (b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b)));
    }
    const float denominator = va + vb + vc;
    if (!(denominator > 0.0f)) { // a degenerate triangle: its nearest corner will do
        return std::min({glm::length(ap), glm::length(bp), glm::length(cp)});
    }
    const float v = vb / denominator, w = vc / denominator;
    return glm::length(p - (a + v * ab + w * ac));
}

float meshDistance(const MeshData& a, const MeshData& b) {
    if (a.triangleCount() == 0 || b.triangleCount() == 0) {
        return a.triangleCount() == b.triangleCount() ? 0.0f
                                                      : std::numeric_limits<float>::infinity();
    }
    return std::max(oneWay(a, b), oneWay(b, a));
}

} // namespace shadelab::geometry
