#pragma once
// Level of detail: which tessellation of a mesh to draw, from how large its bounding sphere
// looks on screen. Plain maths, no GL. The choice depends only on the camera, the sphere and
// the viewport's height, so the same view always draws the same triangles.

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "render/ViewFrustum.h"

namespace shadelab::render {

// The sphere's radius on screen in pixels: r / (d tan(fovY / 2)) * height / 2, with
// 1 / tan(fovY / 2) read from the projection (P[1][1]). Vertical, so the window's aspect ratio
// does not change it. A camera inside the sphere gives infinity: full detail.
float projectedRadiusPixels(const BoundingSphere& world, const glm::vec3& eye,
                            const glm::mat4& projection, int viewportHeight);

// Level 0 is full detail, each next level about a quarter of the triangles. A mesh with
// `levels` tessellations (1 to 4) gets the coarsest one it has below a threshold.
int chooseLevel(float radiusPixels, int levels);

// The thresholds, in pixels of radius: at or above the first, level 0, and so on.
// Each level keeps a default sphere's silhouette edges under about 10 pixels long.
inline constexpr float lodThresholdsPixels[3] = {40.0f, 20.0f, 10.0f};

} // namespace shadelab::render
