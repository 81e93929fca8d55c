// SPDX-License-Identifier: MIT
#pragma once
// The solids beyond the lecture's four meshes: cylinder, cone, torus, icosphere and the Utah
// teapot. Each is centred at the origin, fits in the cube [-1,1]^3, winds its triangles
// counter-clockwise seen from outside, and has unit outward normals, uvs with (0,0) at the
// bottom left and v up, and tangents from those uvs (SCENE_FORMAT.md's tangent rule).
// docs/scene-format.md lists each with its triangle count.

#include "geometry/MeshData.h"

namespace shadelab::geometry {

struct CylinderDesc {
    int slices = 32;    // around the y axis, >= 3
    bool capped = true; // closes the ends with discs at y = -1 and y = +1
};
// Radius 1, from y = -1 to y = 1. 4 * slices triangles capped, 2 * slices open.
// Side: u = atan2(x, z) / 2pi as on the sphere, v = (y + 1) / 2; caps as the cube's +-y faces.
MeshData makeCylinder(const CylinderDesc& desc = {});

struct ConeDesc {
    int slices = 32;    // around the y axis, >= 3
    bool capped = true; // closes the base, a disc at y = -1
};
// Base radius 1 at y = -1, apex at y = +1. 2 * slices triangles capped, slices open: the apex is
// one vertex per slice, so each slice's normal there is its own and none is undefined.
MeshData makeCone(const ConeDesc& desc = {});

struct TorusDesc {
    float majorRadius = 0.75f; // from the y axis to the tube's centre line
    float minorRadius = 0.25f; // of the tube; 0 < minor < major
    int rings = 48;            // around the y axis, >= 3
    int sides = 24;            // around the tube, >= 3
};
// Lies in the xz plane around the y axis. 2 * rings * sides triangles.
// u = ring / rings (around y, from +z), v = side / sides (around the tube, v = 0.5 outermost).
MeshData makeTorus(const TorusDesc& desc = {});

struct IcosphereDesc {
    int subdivisions = 3; // 0 is the icosahedron; each step splits every triangle into four
};
// The unit sphere from a subdivided icosahedron: 20 * 4^subdivisions triangles, all of nearly
// equal size (no crowding at the poles, unlike the uv sphere). Uvs follow the sphere's mapping;
// triangles across the u = 0 seam run u past 1, by at most 0.2 next to the poles (repeat
// wrapping reads the same texels there).
MeshData makeIcosphere(const IcosphereDesc& desc = {});

struct TeapotDesc {
    int tessellation = 8; // quads per side of each of the 32 Bezier patches, >= 2
};
// The Utah teapot (Newell, 1975) from its 32 bicubic patches, spout towards +x, lid up, scaled
// so the box of its control points spans [-1, 1] along x (the handle's back is at x = -1, the
// spout's tip at 0.97) and centred on that box: y in [-0.48, 0.48], z in [-0.61, 0.61]. 64 * n^2 -
// 8 * n triangles for tessellation n: the 8 patches that close in a point (lid knob, bottom) lose
// their n degenerate triangles. Each patch spans the whole texture, as glutSolidTeapot's do.
MeshData makeTeapot(const TeapotDesc& desc = {});

} // namespace shadelab::geometry
