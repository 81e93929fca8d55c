// SPDX-License-Identifier: MIT
#pragma once
// The coarser tessellations of a procedural mesh, for level of detail. The scene names each
// built-in mesh by the key its reader gives it ("sphere 48x31", "tree seed 7", "torus 48x24
// 0.75/0.25", ...), which holds every parameter; the levels are rebuilt from it with fewer
// slices, stacks or subdivisions. Meshes that are already coarse (plane, cube, triangle) and
// OBJ files get none.

#include <memory>
#include <string>
#include <vector>

#include "geometry/MeshData.h"

namespace shadelab::render {

// Levels 1, 2, ... (level 0 is the scene's own mesh), each about a quarter of the triangles
// of the one before; at most 3. Empty when the label is not a procedural mesh.
std::vector<std::shared_ptr<const geometry::MeshData>> coarserLevels(const std::string& label);

} // namespace shadelab::render
