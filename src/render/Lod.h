// SPDX-License-Identifier: MIT
#pragma once
// Level of detail: which tessellation of a mesh to draw, by an error bound. Plain maths, no GL.
// How far each coarser level lies from full detail is measured once per mesh, in object space
// (geometry/MeshDistance.h); the renderer draws the coarsest level whose distance, projected
// where the mesh is nearest to the eye, is under half a pixel, so silhouettes stay where full
// detail puts them. The choice depends only on the camera, the sphere and the viewport's
// height, so the same view always draws the same triangles.

#include <memory>
#include <span>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "geometry/MeshData.h"
#include "render/ViewFrustum.h"

namespace shadelab::render {

// The largest distance a coarser level may show, in pixels: below half a pixel, an edge
// cannot cover a pixel centre that full detail leaves uncovered, or the other way round, by
// more than rounding.
inline constexpr float maxLodErrorPixels = 0.5f;

// The sphere's radius on screen in pixels: r / (d tan(fovY / 2)) * height / 2, with
// 1 / tan(fovY / 2) read from the projection (P[1][1]). Vertical, so the window's aspect ratio
// does not change it. A camera inside the sphere gives infinity: full detail.
float projectedRadiusPixels(const BoundingSphere& world, const glm::vec3& eye,
                            const glm::mat4& projection, int viewportHeight);

// The same radius as if it stood at the sphere's nearest point (distance d - r): how many
// pixels one radius covers there, where the mesh is closest to the eye. Infinite for a camera
// inside the sphere.
float nearestRadiusPixels(const BoundingSphere& world, const glm::vec3& eye,
                          const glm::mat4& projection, int viewportHeight);

// Each level's distance from full detail over the bounding radius: 0 for level 0, then one
// entry per coarser level. Scale-free, so it projects as the radius does.
std::vector<float>
relativeLevelErrors(const geometry::MeshData& full,
                    std::span<const std::shared_ptr<const geometry::MeshData>> coarser,
                    float radius);

// `errorPixels[k]` is level k's distance from full detail projected to the screen (relative
// error * nearestRadiusPixels); errorPixels[0] is full detail's own, 0. The coarsest level
// under maxLodErrorPixels.
int chooseLevel(std::span<const float> errorPixels);

} // namespace shadelab::render
