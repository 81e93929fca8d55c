#pragma once
// The OBJ text that reaches tinyobjloader, made safe first. An OBJ file is untrusted input,
// and tinyobjloader trusts it: `mtllib` makes it open other files (/dev/zero, a FIFO), `vw 0
// 1e10 1` converts an out-of-range float to int, an index beyond int's range overflows atoi,
// and a polygon of 20 000 vertices takes seconds to ear-clip. So the text is rewritten before
// it is parsed: only the directives shadelab uses (v, vn, vt, f) are kept, every number is
// checked and written back in a form the parser reads without surprises, every polygon is
// limited to maxPolygonVertices, and the triangles are counted, so a budget can be checked
// before anything is built.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace shadelab::geometry {

// Largest polygon an OBJ face may have. Models are made of triangles and quads; a polygon
// this size still ear-clips in microseconds, while one of thousands would take seconds.
inline constexpr std::size_t maxPolygonVertices = 64;

// Largest OBJ file read, in bytes. About 2 million triangles; the triangle budget applies too.
inline constexpr std::size_t maxObjFileBytes = 64u * 1024u * 1024u;

struct ObjText {
    std::string text;            // only v, vn, vt and f lines, numbers re-written
    std::uint64_t triangles = 0; // after triangulation: a face of n vertices gives n - 2
};

// Throws std::runtime_error "line N: what is wrong" for a number that is not finite or out
// of float's range, an index that is 0 or out of range, a face of fewer than 3 or more than
// maxPolygonVertices vertices, or a directive missing its numbers. Other directives (mtllib,
// usemtl, o, g, s, vw, l, p, ...) are dropped: shadelab uses none of them.
ObjText sanitizeObj(std::string_view text);

} // namespace shadelab::geometry
