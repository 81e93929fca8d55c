// SPDX-License-Identifier: MIT
#pragma once
// The parts that trees and bushes are made of, and how they are put together. Not part of the
// scene format; Plants.h describes the meshes they make.

#include <glm/vec3.hpp>

#include "geometry/MeshData.h"
#include "geometry/Random.h"

namespace shadelab::geometry::plants {

// A tapered, capped trunk or stem from `base` to `base + height * up`, with the trunk's half
// of the atlas. `up` need not be vertical (a bush's stems lean); it must be unit length.
MeshData stem(const glm::vec3& base, const glm::vec3& up, float height, float bottomRadius,
              float topRadius, int slices);

// A lumpy crown: an icosphere of the given subdivision, squashed to the radii, with a smooth
// random bulge (drawn from `random`), normals from the displaced surface, and the canopy's half
// of the atlas. Star-shaped about its centre, so every normal points away from the centre.
MeshData crown(Random& random, const glm::vec3& centre, const glm::vec3& radii, int subdivisions);

// A cone tier of a conifer: base radius and height, the base at `baseY`, capped underneath,
// with the canopy's half of the atlas.
MeshData tier(float baseY, float height, float radius, int slices);

// `count` leaf cards scattered over a crown's ellipsoid (centre, radii), each a quad facing
// outwards with a random tilt and turn, mapped onto the whole canopy band of the atlas, for a
// leaf texture with alpha drawn with alphaMode mask (geometry/Plants.h, TreeDesc::leafCards).
MeshData leafCards(Random& random, const glm::vec3& centre, const glm::vec3& radii, int count);
// The same over a conifer's cone tier (as tier() takes it).
MeshData coneCards(Random& random, float baseY, float height, float radius, int count);

// Appends `part` to `mesh`, renumbering its indices.
void append(MeshData& mesh, const MeshData& part);

// Scales and moves the whole plant uniformly so that it stands on y = -1, its trunk on the y
// axis, and fits in [-1,1]^3 (its height 2 if that fits, otherwise its width 2).
void standInUnitCube(MeshData& mesh);

} // namespace shadelab::geometry::plants
