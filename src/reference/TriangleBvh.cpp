// SPDX-License-Identifier: MIT
// The reference's BVH (see TriangleBvh.h): median splits along the widest axis of the
// triangles' centroids, leaves of at most 4 triangles, and a stack walk with slab tests.

#include "reference/TriangleBvh.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace shadelab::reference {

using glm::dvec3;

bool intersectTriangle(const dvec3& origin, const dvec3& direction, const WorldTriangle& tri,
                       double& t, dvec3& barycentric) {
    const dvec3 e1 = tri.p1 - tri.p0, e2 = tri.p2 - tri.p0;
    const dvec3 q = glm::cross(direction, e2);
    const double det = glm::dot(e1, q);
    if (std::abs(det) < 1e-300) {
        return false;
    }
    const double inverse = 1.0 / det;
    const dvec3 s = origin - tri.p0;
    const double u = glm::dot(s, q) * inverse;
    if (u < 0.0 || u > 1.0) {
        return false;
    }
    const dvec3 r = glm::cross(s, e1);
    const double v = glm::dot(direction, r) * inverse;
    if (v < 0.0 || u + v > 1.0) {
        return false;
    }
    t = glm::dot(e2, r) * inverse;
    barycentric = {1.0 - u - v, u, v};
    return true;
}

TriangleBvh::TriangleBvh(std::vector<WorldTriangle> triangles) : triangles_(std::move(triangles)) {
    if (!triangles_.empty()) {
        nodes_.reserve(2 * triangles_.size() / 4 + 2);
        build(0, static_cast<std::uint32_t>(triangles_.size()));
    }
}

std::uint32_t TriangleBvh::build(std::uint32_t first, std::uint32_t count) {
    const auto index = static_cast<std::uint32_t>(nodes_.size());
    nodes_.push_back({});
    dvec3 lo(std::numeric_limits<double>::infinity()), hi(-lo);
    dvec3 centreLo = lo, centreHi = hi;
    for (std::uint32_t i = first; i < first + count; ++i) {
        const WorldTriangle& tri = triangles_[i];
        lo = glm::min(lo, glm::min(tri.p0, glm::min(tri.p1, tri.p2)));
        hi = glm::max(hi, glm::max(tri.p0, glm::max(tri.p1, tri.p2)));
        const dvec3 centre = (tri.p0 + tri.p1 + tri.p2) / 3.0;
        centreLo = glm::min(centreLo, centre);
        centreHi = glm::max(centreHi, centre);
    }
    nodes_[index].lo = lo;
    nodes_[index].hi = hi;
    const dvec3 extent = centreHi - centreLo;
    if (count <= 4 || std::max({extent.x, extent.y, extent.z}) <= 0.0) {
        nodes_[index].first = first;
        nodes_[index].count = count;
        return index;
    }
    const int axis = extent.x >= extent.y && extent.x >= extent.z ? 0
                     : extent.y >= extent.z                       ? 1
                                                                  : 2;
    const std::uint32_t half = count / 2;
    std::nth_element(
        triangles_.begin() + first, triangles_.begin() + first + half,
        triangles_.begin() + first + count, [axis](const WorldTriangle& a, const WorldTriangle& b) {
            return a.p0[axis] + a.p1[axis] + a.p2[axis] < b.p0[axis] + b.p1[axis] + b.p2[axis];
        });
    build(first, half); // the left child is the next node
    const std::uint32_t right = build(first + half, count - half);
    nodes_[index].first = right;
    nodes_[index].count = 0;
    return index;
}

bool TriangleBvh::anyHit(const dvec3& origin, const dvec3& direction, double tMin,
                         double tMax) const {
    if (nodes_.empty()) {
        return false;
    }
    const dvec3 inverse = 1.0 / direction; // infinities where a component is 0 work in slabs
    std::uint32_t stack[64];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const Node& node = nodes_[stack[--top]];
        double t0 = tMin, t1 = tMax;
        bool outside = false;
        for (int a = 0; a < 3 && !outside; ++a) {
            double tNear = (node.lo[a] - origin[a]) * inverse[a];
            double tFar = (node.hi[a] - origin[a]) * inverse[a];
            if (std::isnan(tNear) || std::isnan(tFar)) {
                // 0 * infinity: the ray runs inside the slab's plane; keep it unless outside.
                outside = origin[a] < node.lo[a] || origin[a] > node.hi[a];
                continue;
            }
            if (tNear > tFar) {
                std::swap(tNear, tFar);
            }
            t0 = std::max(t0, tNear);
            t1 = std::min(t1, tFar);
            outside = t0 > t1;
        }
        if (outside) {
            continue;
        }
        if (node.count == 0) {
            const auto self = static_cast<std::uint32_t>(&node - nodes_.data());
            stack[top++] = node.first;
            stack[top++] = self + 1;
            continue;
        }
        for (std::uint32_t i = node.first; i < node.first + node.count; ++i) {
            double t = 0.0;
            dvec3 barycentric;
            if (intersectTriangle(origin, direction, triangles_[i], t, barycentric) && t > tMin &&
                t < tMax) {
                return true;
            }
        }
    }
    return false;
}

} // namespace shadelab::reference
