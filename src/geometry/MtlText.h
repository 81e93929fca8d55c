// SPDX-License-Identifier: MIT
#pragma once
// A Wavefront material library (.mtl) read as plain data, with no file access: the caller
// reads the file through its confined access (scene/loader/ModelFiles.h) and maps the values
// onto the lighting parameters (scene/loader/ObjMaterials.h, docs/scene-format.md). Only what
// shadelab uses is kept; the texture maps it does not draw yet are listed, so the caller can
// say so once.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

namespace shadelab::geometry {

// The largest .mtl file read: real ones are a few kilobytes a material.
inline constexpr std::size_t maxMtlFileBytes = 4u * 1024u * 1024u;

struct MtlMaterial {
    std::string name;     // `newmtl NAME`
    std::size_t line = 0; // of its newmtl
    std::optional<glm::vec3> ka, kd, ks;
    std::optional<float> ns;      // the specular exponent
    std::optional<float> opacity; // `d`, or 1 - `Tr` (the last one written wins)
    std::optional<int> illum;     // the illumination model, 0 to 10
    std::string mapKd;            // the diffuse texture's file, as written ('\' read as '/')
    std::size_t mapKdLine = 0;
    std::vector<std::string> unusedMaps; // e.g. "map_Bump", "norm": not drawn (yet)
};

// Throws std::runtime_error "line N: what is wrong" for a colour or number that is not finite
// numbers, a statement before the first newmtl, or UTF-16 text. Directives shadelab does not
// use (Ni, Ke, Tf, sharpness, the PBR extension...) are skipped.
std::vector<MtlMaterial> parseMtl(std::string_view text);

} // namespace shadelab::geometry
