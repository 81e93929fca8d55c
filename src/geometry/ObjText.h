// SPDX-License-Identifier: MIT
#pragma once
// The OBJ text that reaches tinyobjloader, made safe first. An OBJ file is untrusted input,
// and tinyobjloader trusts it: `mtllib` makes it open other files (/dev/zero, a FIFO), `vw 0
// 1e10 1` converts an out-of-range float to int, an index beyond int's range overflows atoi,
// and its own triangulation takes seconds on a polygon of 20 000 vertices (and draws concave
// ones wrongly, so ObjLoader asks it for none and clips them itself, PolygonTriangulation.h).
// Its per-face counts are bytes, so the counts are taken here. So the text is rewritten before
// it is parsed: only the geometry directives (v, vn, vt, f) are kept, every number is
// checked and written back in a form the parser reads without surprises, every polygon is
// limited to maxPolygonVertices, and the triangles are counted, so a budget can be checked
// before anything is built.
//
// What mainstream loaders (tinyobjloader, assimp) read is read here too: CR, LF and CRLF line
// endings, a UTF-8 byte-order mark, and a `vn` or `vt` that is not finite numbers, which is
// kept as a placeholder and marked bad, so only the faces that use it lose it (ObjLoader).
//
// `mtllib`, `usemtl`, `o` and `g` never reach the parser: they are recorded here, `mtllib` as
// names that the caller reads through its own confined file access (scene/loader/ModelFiles.h),
// and the others as one part index per face, so the parser can open no file.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace shadelab::geometry {

// Largest polygon an OBJ face may have: far beyond real files (Blender n-gon caps, text and CAD
// outlines stay in the hundreds), and still triangulated in time linear in its size
// (PolygonTriangulation.h; docs/security.md gives the measured worst case).
inline constexpr std::size_t maxPolygonVertices = 65536;

// Largest OBJ file read by default, in bytes: about 2 million triangles. A scene raises it
// with SHADELAB_MAX_OBJ_BYTES (scene/Budget.h); the triangle budget applies too.
inline constexpr std::size_t maxObjFileBytes = 64u * 1024u * 1024u;

// The longest `o`, `g`, `usemtl` or `mtllib` name kept; a longer one is refused.
inline constexpr std::size_t maxObjNameBytes = 1024;

// One run of faces that share a name (the last `o` or `g`) and a material (`usemtl`); a name or
// material may be empty (none given yet). Parts are listed in order of first appearance.
struct ObjPartKey {
    std::string name;
    std::string material;
    bool operator==(const ObjPartKey&) const = default;
};

// A material library that an `mtllib` line names, as written, and the line.
struct ObjLibrary {
    std::string file;
    std::size_t line = 0;
};

struct ObjText {
    std::string text;            // only v, vn, vt and f lines, numbers re-written
    std::uint64_t triangles = 0; // after triangulation: a face of n vertices gives n - 2
    // One entry per `f` line, in file order: its corner count and its line number.
    std::vector<std::uint32_t> faceSizes;
    std::vector<std::size_t> faceLines;
    // The `vn` and `vt` (counted from 0 in file order) that were not finite numbers: written
    // as zeros, so the parser's numbering stays the file's, and never used.
    std::vector<std::uint32_t> badNormals;
    std::vector<std::uint32_t> badUvs;
    // The parts, and for each `f` line (in file order) the index of its part.
    std::vector<ObjPartKey> parts;
    std::vector<std::uint32_t> faceParts;
    std::vector<ObjLibrary> libraries; // every mtllib name, in file order, duplicates dropped
};

// Throws std::runtime_error "line N: what is wrong" for a `v` number that is not finite or out
// of float's range, an index that is 0 or out of range, a face of fewer than 3 or more than
// maxPolygonVertices vertices, a `v` missing its numbers, a name longer than maxObjNameBytes,
// or UTF-16 text. Other directives (s, vw, l, p, ...) are dropped: shadelab uses none of them.
ObjText sanitizeObj(std::string_view text);

} // namespace shadelab::geometry
