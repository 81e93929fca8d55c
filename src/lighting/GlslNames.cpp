// SPDX-License-Identifier: MIT
// The names a model file's parameter may not take (docs/model-files.md, "Names"): each would
// either not compile as a uniform's name or hide something the file's own code calls.
#include <algorithm>
#include <array>
#include <string>

#include "lighting/ModelFile.h"

namespace shadelab::lighting {
namespace {

using namespace std::string_view_literals;

// Desktop GLSL 4.50's keywords and the words it reserves for the future.
constexpr std::array keywords{
    "attribute"sv,
    "const"sv,
    "uniform"sv,
    "varying"sv,
    "buffer"sv,
    "shared"sv,
    "coherent"sv,
    "volatile"sv,
    "restrict"sv,
    "readonly"sv,
    "writeonly"sv,
    "layout"sv,
    "centroid"sv,
    "flat"sv,
    "smooth"sv,
    "noperspective"sv,
    "patch"sv,
    "sample"sv,
    "break"sv,
    "continue"sv,
    "do"sv,
    "for"sv,
    "while"sv,
    "switch"sv,
    "case"sv,
    "default"sv,
    "if"sv,
    "else"sv,
    "subroutine"sv,
    "in"sv,
    "out"sv,
    "inout"sv,
    "float"sv,
    "double"sv,
    "int"sv,
    "void"sv,
    "bool"sv,
    "true"sv,
    "false"sv,
    "invariant"sv,
    "precise"sv,
    "discard"sv,
    "return"sv,
    "mat2"sv,
    "mat3"sv,
    "mat4"sv,
    "dmat2"sv,
    "dmat3"sv,
    "dmat4"sv,
    "mat2x2"sv,
    "mat2x3"sv,
    "mat2x4"sv,
    "mat3x2"sv,
    "mat3x3"sv,
    "mat3x4"sv,
    "mat4x2"sv,
    "mat4x3"sv,
    "mat4x4"sv,
    "vec2"sv,
    "vec3"sv,
    "vec4"sv,
    "ivec2"sv,
    "ivec3"sv,
    "ivec4"sv,
    "bvec2"sv,
    "bvec3"sv,
    "bvec4"sv,
    "dvec2"sv,
    "dvec3"sv,
    "dvec4"sv,
    "uint"sv,
    "uvec2"sv,
    "uvec3"sv,
    "uvec4"sv,
    "lowp"sv,
    "mediump"sv,
    "highp"sv,
    "precision"sv,
    "sampler1D"sv,
    "sampler2D"sv,
    "sampler3D"sv,
    "samplerCube"sv,
    "sampler2DShadow"sv,
    "samplerCubeShadow"sv,
    "sampler2DArray"sv,
    "image2D"sv,
    "struct"sv,
    "common"sv,
    "partition"sv,
    "active"sv,
    "asm"sv,
    "class"sv,
    "union"sv,
    "enum"sv,
    "typedef"sv,
    "template"sv,
    "this"sv,
    "resource"sv,
    "goto"sv,
    "inline"sv,
    "noinline"sv,
    "public"sv,
    "static"sv,
    "extern"sv,
    "external"sv,
    "interface"sv,
    "long"sv,
    "short"sv,
    "half"sv,
    "fixed"sv,
    "unsigned"sv,
    "superp"sv,
    "input"sv,
    "output"sv,
    "hvec2"sv,
    "hvec3"sv,
    "hvec4"sv,
    "fvec2"sv,
    "fvec3"sv,
    "fvec4"sv,
    "sampler3DRect"sv,
    "filter"sv,
    "sizeof"sv,
    "cast"sv,
    "namespace"sv,
    "using"sv,
    "atomic_uint"sv,
    "samplerBuffer"sv,
    "sampler2DRect"sv,
};

// GLSL's built-in functions (angle, exponential, common, geometric, matrix, vector relational,
// texture and derivative functions) and the variables a fragment or vertex stage declares.
constexpr std::array builtins{
    "radians"sv,
    "degrees"sv,
    "sin"sv,
    "cos"sv,
    "tan"sv,
    "asin"sv,
    "acos"sv,
    "atan"sv,
    "sinh"sv,
    "cosh"sv,
    "tanh"sv,
    "asinh"sv,
    "acosh"sv,
    "atanh"sv,
    "pow"sv,
    "exp"sv,
    "log"sv,
    "exp2"sv,
    "log2"sv,
    "sqrt"sv,
    "inversesqrt"sv,
    "abs"sv,
    "sign"sv,
    "floor"sv,
    "trunc"sv,
    "round"sv,
    "roundEven"sv,
    "ceil"sv,
    "fract"sv,
    "mod"sv,
    "modf"sv,
    "min"sv,
    "max"sv,
    "clamp"sv,
    "mix"sv,
    "step"sv,
    "smoothstep"sv,
    "isnan"sv,
    "isinf"sv,
    "floatBitsToInt"sv,
    "floatBitsToUint"sv,
    "intBitsToFloat"sv,
    "uintBitsToFloat"sv,
    "fma"sv,
    "frexp"sv,
    "ldexp"sv,
    "length"sv,
    "distance"sv,
    "dot"sv,
    "cross"sv,
    "normalize"sv,
    "faceforward"sv,
    "reflect"sv,
    "refract"sv,
    "matrixCompMult"sv,
    "outerProduct"sv,
    "transpose"sv,
    "determinant"sv,
    "inverse"sv,
    "lessThan"sv,
    "lessThanEqual"sv,
    "greaterThan"sv,
    "greaterThanEqual"sv,
    "equal"sv,
    "notEqual"sv,
    "any"sv,
    "all"sv,
    "not"sv,
    "texture"sv,
    "textureSize"sv,
    "texelFetch"sv,
    "textureLod"sv,
    "textureGrad"sv,
    "textureOffset"sv,
    "textureProj"sv,
    "dFdx"sv,
    "dFdy"sv,
    "fwidth"sv,
    "packUnorm2x16"sv,
    "unpackUnorm2x16"sv,
    "packHalf2x16"sv,
    "unpackHalf2x16"sv,
    "bitCount"sv,
    "findLSB"sv,
    "findMSB"sv,
    "bitfieldExtract"sv,
    "bitfieldInsert"sv,
    "bitfieldReverse"sv,
    "uaddCarry"sv,
    "usubBorrow"sv,
    "umulExtended"sv,
    "imulExtended"sv,
    "emit"sv,
    "EmitVertex"sv,
    "EndPrimitive"sv,
    "barrier"sv,
    "main"sv,
};

template <std::size_t N>
bool contains(const std::array<std::string_view, N>& list, std::string_view name) {
    return std::find(list.begin(), list.end(), name) != list.end();
}

} // namespace

bool isGlslKeyword(std::string_view name) {
    return contains(keywords, name);
}

bool isGlslBuiltin(std::string_view name) {
    return contains(builtins, name) || name.starts_with("gl_");
}

std::string parameterNameProblem(std::string_view name) {
    const auto identifierChar = [](char c) {
        return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
               c == '_';
    };
    if (name.empty() || (name[0] >= '0' && name[0] <= '9') ||
        !std::all_of(name.begin(), name.end(), identifierChar)) {
        return "is not a GLSL identifier (letters, digits and _, not starting with a digit)";
    }
    if (isGlslKeyword(name)) {
        return "is a GLSL keyword";
    }
    if (isGlslBuiltin(name)) {
        return "is a GLSL built-in";
    }
    if (name.find("__") != std::string_view::npos) {
        return "holds __, which GLSL reserves";
    }
    // shadelab's own names in the composed program all start so (docs/model-files.md).
    if (name.starts_with("shadelab")) {
        return "starts with shadelab, which shadelab reserves for its own GLSL names";
    }
    return {};
}

std::string_view typeName(ModelParameterType type) {
    switch (type) {
    case ModelParameterType::Float:
        return "float";
    case ModelParameterType::Bool:
        return "bool";
    case ModelParameterType::Colour:
        return "color";
    }
    return "float";
}

} // namespace shadelab::lighting
