// SPDX-License-Identifier: MIT
#pragma once
// A Wavefront material library (.mtl) read as plain data, with no file access: the caller
// reads the file through its confined access (scene/loader/ModelFiles.h) and maps the values
// onto the lighting parameters and maps (scene/loader/ModelMaterials.h, docs/scene-format.md,
// "OBJ maps"). Only what shadelab uses is kept; the texture maps it does not draw yet are
// listed, so the caller can say so once.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "geometry/MtlMapText.h"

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
    // Each map: the last statement of its kind wins, as the last `d` or `Tr` does.
    MtlMap mapKd; // the diffuse texture
    MtlMap mapKs; // the specular colour's
    MtlMap mapNs; // the specular exponent's (a scalar map)
    MtlMap mapD;  // the dissolve's, that is opacity's (a scalar map)
    MtlMap bump;  // `norm`, else `map_Bump` or `bump`: a normal map, or a height map
    // Maps that a later statement of their kind replaced (or a map_Bump beside a norm), each
    // naming a file other than the one drawn: the caller says they are not drawn.
    std::vector<MtlMap> replaced;
    std::vector<std::string> unusedMaps; // e.g. "map_Ka", "disp": not drawn (yet)
};

// Throws std::runtime_error "line N: what is wrong" for a colour or number that is not finite
// numbers, a statement before the first newmtl, or UTF-16 text. Directives shadelab does not
// use (Ni, Ke, Tf, sharpness, the PBR extension...) are skipped.
std::vector<MtlMaterial> parseMtl(std::string_view text);

} // namespace shadelab::geometry
