// SPDX-License-Identifier: MIT
#pragma once
// The procedural meshes of SCENE_FORMAT.md, all centred at the origin, and the OBJ loader.

#include <filesystem>
#include <string>
#include <vector>

#include "geometry/MeshData.h"
#include "geometry/Plants.h" // tree, bush
#include "geometry/Shapes.h" // cylinder, cone, torus, icosphere, teapot
#include "geometry/SmoothNormals.h"

namespace shadelab::geometry {

struct SphereDesc {
    int slices = 48; // around the y axis; with 31 stacks this gives the lecture's 2880 triangles
    int stacks = 31; // from pole to pole
};

// The unit sphere. Triangle count is 2 * slices * (stacks - 1): the pole caps are fans.
MeshData makeSphere(const SphereDesc& desc = {});
// The square [-1,1] x {0} x [-1,1], facing +y.
MeshData makePlane();
// The cube [-1,1]^3 with one flat normal per face (24 vertices).
MeshData makeCube();
// The lecture's first triangle, in the z = 0 plane, facing +z.
MeshData makeTriangle();

// Loads a Wavefront OBJ file. Throws std::runtime_error saying what is wrong (the caller names
// the file): unreadable (FileReadError), refused by sanitizeObj (ObjText.h), a vertex (`v`)
// index the file does not define, or no triangle with area.
// Missing normals are computed per face; tangents follow SCENE_FORMAT.md.
// Where the normals come from ("normals" of a file mesh, docs/scene-format.md).
enum class ObjNormals {
    File,   // the file's `vn`; a face without them gets its face normal (the default)
    Flat,   // every face its face normal, whatever the file says
    Smooth, // angle-weighted vertex normals with a crease angle (SmoothNormals.h), replacing `vn`
};
struct ObjOptions {
    ObjNormals normals = ObjNormals::File;
    float creaseDegrees =
        defaultCreaseDegrees; // Smooth only: faces meeting at more keep separate normals
};
MeshData loadObj(const std::filesystem::path& file, const ObjOptions& options = {});
// The same from text already made safe; a caller that checks a budget first uses this.
// A file that mainstream loaders read with a warning (a face whose `vn` or `vt` is undefined
// or not finite, a polygon that crosses itself) loads, and each such kind adds one line to
// `warnings`, with the count and the first line number.
struct ObjText;
MeshData loadObj(const ObjText& obj, const ObjOptions& options = {},
                 std::vector<std::string>* warnings = nullptr);

// The tangent rule for meshes without UV-derived tangents: normalize(cross(y, n)), and
// (1,0,0) where that is degenerate. The sphere's rule (n.z, 0, -n.x) is the same vector.
glm::vec3 fallbackTangent(const glm::vec3& normal);
// Tangents from texture coordinates (per-triangle dPdu, accumulated per vertex and
// orthogonalised against the normal); vertices whose UVs are degenerate use the fallback.
void computeTangentsFromUvs(MeshData& mesh);

} // namespace shadelab::geometry
