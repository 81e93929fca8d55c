// SPDX-License-Identifier: MIT
#include "render/StageInterface.h"

#include <array>

namespace shadelab::render {
namespace {

constexpr std::uint8_t F = shadingBit::flat;
constexpr std::uint8_t G = shadingBit::gouraud;
constexpr std::uint8_t P = shadingBit::phong;
constexpr Crossing toGeometry = Crossing::intoGeometry;
constexpr Crossing toFragment = Crossing::intoFragment;
constexpr Need any = Need::any;
constexpr Need yes = Need::yes;
constexpr Need no = Need::no;
constexpr bool parts = true;
constexpr bool one = false;
constexpr bool flat = true;
constexpr bool smooth = false;

// The v prefix: written by the vertex stage; g: by flat shading's face, in flat.geom or, with
// no geometry stage, in the vertex stage from a faced mesh (render/FacedMesh.h). Rows of one
// name exclude each other. What each carries is said where it is computed: lighting.glsl (K
// and S of C = t (.) K + S), shadows.glsl (the parts), docs/lighting.md "Back faces" (vBack*).
// clang-format off
constexpr std::array<Varying, 30> all{{
    // name            type    array  interp  crossing    shading textured shadows uvs
    // ---- into flat.geom: each vertex's world-space frame; the face is made there
    {"vWorldPosition", "vec3", one,   smooth, toGeometry, F,      any,     any,    any},
    {"vWorldNormal",   "vec3", one,   smooth, toGeometry, F,      any,     any,    any},
    {"vWorldTangent",  "vec3", one,   smooth, toGeometry, F,      any,     any,    any},
    {"vUv",            "vec2", one,   smooth, toGeometry, F,      any,     any,    yes},
    // ---- into the fragment stage, flat shading: the face's colour, or its K and S, or parts
    {"gColor",         "vec3", one,   flat,   toFragment, F,      no,      no,     any},
    {"gK",             "vec3", one,   flat,   toFragment, F,      yes,     no,     any},
    {"gS",             "vec3", one,   flat,   toFragment, F,      yes,     no,     any},
    {"gParts",         "vec3", parts, flat,   toFragment, F,      no,      yes,    any},
    {"gK",             "vec3", parts, flat,   toFragment, F,      yes,     yes,    any},
    {"gS",             "vec3", parts, flat,   toFragment, F,      yes,     yes,    any},
    // where the fragment looks its shadows up, and the face's normal for the bias
    {"gWorldPosition", "vec3", one,   smooth, toFragment, F,      any,     yes,    any},
    {"gFaceNormal",    "vec3", one,   flat,   toFragment, F,      any,     yes,    any},
    {"gUv",            "vec2", one,   smooth, toFragment, F,      any,     any,    yes},
    // ---- into the fragment stage, Gouraud shading: both sides' colours, K and S, or parts
    {"vColor",         "vec3", one,   smooth, toFragment, G,      no,      no,     any},
    {"vBackColor",     "vec3", one,   smooth, toFragment, G,      no,      no,     any},
    {"vK",             "vec3", one,   smooth, toFragment, G,      yes,     no,     any},
    {"vS",             "vec3", one,   smooth, toFragment, G,      yes,     no,     any},
    {"vBackK",         "vec3", one,   smooth, toFragment, G,      yes,     no,     any},
    {"vBackS",         "vec3", one,   smooth, toFragment, G,      yes,     no,     any},
    {"vParts",         "vec3", parts, smooth, toFragment, G,      no,      yes,    any},
    {"vBackParts",     "vec3", parts, smooth, toFragment, G,      no,      yes,    any},
    {"vK",             "vec3", parts, smooth, toFragment, G,      yes,     yes,    any},
    {"vS",             "vec3", parts, smooth, toFragment, G,      yes,     yes,    any},
    {"vBackK",         "vec3", parts, smooth, toFragment, G,      yes,     yes,    any},
    {"vBackS",         "vec3", parts, smooth, toFragment, G,      yes,     yes,    any},
    // ---- into the fragment stage, Gouraud and Phong: where the fragment is and its normal
    // (Phong lights there; Gouraud finds the side it sees and looks its shadows up there)
    {"vWorldPosition", "vec3", one,   smooth, toFragment, G | P,  any,     any,    any},
    {"vWorldNormal",   "vec3", one,   smooth, toFragment, G | P,  any,     any,    any},
    {"vWorldTangent",  "vec3", one,   smooth, toFragment, P,      any,     any,    any},
    {"vUv",            "vec2", one,   smooth, toFragment, G | P,  any,     any,    yes},
}};
// clang-format on

// flat.geom reads its inputs as arrays over the triangle's vertices; an array input would be
// an array of arrays, which GLSL 3.30 lacks.
static_assert([] {
    for (const Varying& v : all) {
        if (v.crossing == Crossing::intoGeometry && (v.shadowParts || (v.shadings & ~F) != 0)) {
            return false;
        }
    }
    return true;
}());

bool meets(Need need, bool value) {
    return need == Need::any || (need == Need::yes) == value;
}

std::uint8_t bitOf(lighting::Shading shading) {
    switch (shading) {
    case lighting::Shading::Flat:
        return F;
    case lighting::Shading::Gouraud:
        return G;
    case lighting::Shading::Phong:
        return P;
    }
    return P;
}

// One declaration: [flat] in|out TYPE NAME[SHADOW_PARTS]. flat.geom's inputs are per vertex
// of its triangle; sized, so that they need not follow its `layout(triangles) in`.
std::string declaration(const Varying& v, std::string_view direction, bool perVertex) {
    std::string line = v.flat ? "flat " : "";
    line += std::string(direction) + " " + std::string(v.type) + " " + std::string(v.name);
    line += v.shadowParts ? "[SHADOW_PARTS]" : "";
    line += perVertex ? "[3]" : "";
    return line + ";\n";
}

// The rows of one crossing in `key`'s program, declared with `direction`.
std::string declarations(const InterfaceKey& key, Crossing crossing, std::string_view direction,
                         bool perVertex = false) {
    std::string text;
    for (const Varying& v : all) {
        if (v.crossing == crossing && present(v, key)) {
            text += declaration(v, direction, perVertex);
        }
    }
    return text;
}

} // namespace

std::span<const Varying> surfaceVaryings() {
    return all;
}

bool present(const Varying& varying, const InterfaceKey& key) {
    if (varying.crossing == Crossing::intoGeometry && !key.geometryStage) {
        return false;
    }
    return (varying.shadings & bitOf(key.shading)) != 0 && meets(varying.textured, key.textured) &&
           meets(varying.shadows, key.shadows) && meets(varying.surfaceUvs, key.surfaceUvs);
}

std::string stageInterfaceGlsl(GLenum stage, const InterfaceKey& key) {
    switch (stage) {
    case GL_VERTEX_SHADER:
        return declarations(key, key.geometryStage ? toGeometry : toFragment, "out");
    case GL_GEOMETRY_SHADER:
        return declarations(key, toGeometry, "in", true) + declarations(key, toFragment, "out");
    default:
        return declarations(key, toFragment, "in");
    }
}

} // namespace shadelab::render
