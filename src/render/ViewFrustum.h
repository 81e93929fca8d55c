// SPDX-License-Identifier: MIT
#pragma once
// Bounding spheres and the view frustum, for culling. Plain maths, no GL.

#include <array>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "geometry/MeshData.h"

namespace shadelab::render {

struct BoundingSphere {
    glm::vec3 centre{0.0f};
    float radius = 0.0f;
};

// Centred on the mesh's bounding box, radius to its farthest vertex: never smaller than the
// mesh, and tight enough for the spheres, plants and boxes of the course.
BoundingSphere boundingSphere(const geometry::MeshData& mesh);
// The sphere around the transformed sphere: the centre moves with M, the radius grows by the
// largest scale of M's columns, so non-uniform scale still stays inside.
BoundingSphere transformSphere(const BoundingSphere& local, const glm::mat4& model);

// The six planes of projection * view (Gribb and Hartmann, 2001), normalised so a plane's
// dot product with a point is its signed distance in world units; inside is positive.
class ViewFrustum {
public:
    explicit ViewFrustum(const glm::mat4& projectionTimesView);
    // False only when the sphere lies wholly outside one plane: an object that is kept may
    // still be off screen near a corner, but one that is dropped never covers a pixel.
    bool intersects(const BoundingSphere& sphere) const;

private:
    std::array<glm::vec4, 6> planes_;
};

} // namespace shadelab::render
