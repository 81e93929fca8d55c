// SPDX-License-Identifier: MIT
#pragma once
// Reading a glTF primitive's accessors into a MeshData, with every range checked against the
// buffer it points into before a byte is read (GltfModel.h). Private to GltfModel.cpp and the
// fuzz target.

#include <cstdint>
#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "geometry/MeshData.h"

namespace shadelab::geometry::gltf {

// The triangles a primitive will draw (0 for points and lines), once its index and position
// accessors are checked: what the budget is charged before anything is built. A primitive
// counts at least a third of its vertices, so vertex memory is bounded by the same budget.
std::uint64_t primitiveCost(const tinygltf::Model& model, const tinygltf::Primitive& primitive,
                            const std::string& where);

// The primitive as triangles: positions, normals (the face's where the file has none, as the
// glTF specification asks), uvs with v flipped to shadelab's bottom-left origin, and tangents
// (the file's, else from the uvs). Throws GltfError naming `where` and the accessor.
MeshData readPrimitive(const tinygltf::Model& model, const tinygltf::Primitive& primitive,
                       const std::string& where);

} // namespace shadelab::geometry::gltf
