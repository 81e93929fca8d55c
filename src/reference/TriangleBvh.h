// SPDX-License-Identifier: MIT
#pragma once
// A bounding-volume hierarchy over world-space triangles, for the reference's exact shadow
// rays: "does this segment meet any triangle?" in O(log n) instead of a loop over every
// triangle, so a test scene of a few thousand triangles stays fast.

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

namespace shadelab::reference {

struct WorldTriangle {
    glm::dvec3 p0, p1, p2;
};

// Möller-Trumbore: whether the ray origin + t direction meets the triangle, with its ray
// parameter t and the barycentrics (b0, b1, b2) of the hit (t may be any sign).
bool intersectTriangle(const glm::dvec3& origin, const glm::dvec3& direction,
                       const WorldTriangle& triangle, double& t, glm::dvec3& barycentric);

class TriangleBvh {
public:
    explicit TriangleBvh(std::vector<WorldTriangle> triangles);

    // Whether origin + t direction meets a triangle for some t in (tMin, tMax).
    bool anyHit(const glm::dvec3& origin, const glm::dvec3& direction, double tMin,
                double tMax) const;

    std::size_t triangleCount() const { return triangles_.size(); }

private:
    struct Node {
        glm::dvec3 lo, hi;
        std::uint32_t first = 0; // a leaf: its first triangle; an inner node: its right child
        std::uint32_t count = 0; // triangles of a leaf; 0 for an inner node (left child next)
    };
    std::uint32_t build(std::uint32_t first, std::uint32_t count);

    std::vector<WorldTriangle> triangles_;
    std::vector<Node> nodes_;
};

} // namespace shadelab::reference
