// SPDX-License-Identifier: MIT
#pragma once
// Flat shading without a geometry stage (WebGL2 has none): every triangle gets three vertices
// of its own, and each carries what flat.geom would compute for the face, in object space:
// the face normal (turned to agree with the vertex normals), the mean tangent and the
// centroid. The vertex stage then shades the face once per vertex, with the same inputs at all
// three, so every pixel of the face gets the colour that flat.geom gives it (docs/web.md).

#include <vector>

#include <glm/vec3.hpp>

#include "geometry/MeshData.h"

namespace shadelab::render {

struct FacedVertex {
    geometry::Vertex vertex; // its own position and uv; the face's normal and tangent
    glm::vec3 faceCentre{0.0f};
};

// Three vertices per triangle of `mesh`, in its order; a triangle's three are one face.
std::vector<FacedVertex> facedVertices(const geometry::MeshData& mesh);

} // namespace shadelab::render
