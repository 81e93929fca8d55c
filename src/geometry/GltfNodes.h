// SPDX-License-Identifier: MIT
#pragma once
// The parts of a parsed glTF model beside its accessors (see GltfModel.h): materials, the node
// tree, the meshes (charged to the budget first) and the KHR_lights_punctual lights and
// cameras, each copied out of tinygltf's model into GltfModel's plain data, with every index
// checked. Private to GltfModel.cpp.

#include <tiny_gltf.h>

#include "geometry/GltfModel.h"

namespace shadelab::geometry::gltf {

void readMaterials(const tinygltf::Model& in, GltfModel& out);
// Checks every child and scene index, and that no node has two parents (a cycle included).
void readNodes(const tinygltf::Model& in, GltfModel& out);
// Only the meshes that a node of the tree uses, charged (drawn triangles) before any is built.
void readMeshes(const tinygltf::Model& in, const GltfSources& sources, GltfModel& out);
void readLightsAndCameras(const tinygltf::Model& in, GltfModel& out);

} // namespace shadelab::geometry::gltf
