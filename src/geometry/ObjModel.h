// SPDX-License-Identifier: MIT
#pragma once
// An OBJ model as its author made it: one mesh per part, where a part is the faces that share
// a name (`o`/`g`) and a material (`usemtl`), and the material libraries it names (`mtllib`,
// read by the caller through confined file access). The materials themselves are MtlText.h's.

#include <string>
#include <vector>

#include "geometry/Meshes.h"
#include "geometry/ObjText.h"

namespace shadelab::geometry {

struct ObjPart {
    ObjPartKey key; // its `o`/`g` name and `usemtl` material, each possibly empty
    MeshData mesh;
};

// The model of `obj`, split into its parts in order of first appearance. Normals (smooth ones
// included) and tangents are computed over the whole model before it is split, so a border
// between two parts shows no seam. A part whose faces all lack area is left out. Warnings and
// errors are loadObj's.
std::vector<ObjPart> loadObjParts(const ObjText& obj, const ObjOptions& options = {},
                                  std::vector<std::string>* warnings = nullptr);

// `whole` cut into the parts that `triangleParts` (one entry per triangle) names; each part
// keeps only the vertices its triangles use, in their first use's order.
std::vector<ObjPart> splitParts(MeshData whole, const std::vector<std::uint32_t>& triangleParts,
                                const std::vector<ObjPartKey>& keys);

} // namespace shadelab::geometry
