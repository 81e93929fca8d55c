// SPDX-License-Identifier: MIT
#pragma once
// A look at a glTF file's JSON before tinygltf parses it (GltfModel.cpp), so that:
// - what glTF allows and tinygltf refuses is read (a buffer without `uri` in a .gltf, which the
//   specification leaves undefined unless something reads it; a data: URI whose media type
//   tinygltf does not list; an image of another type that no texture draws from);
// - what shadelab refuses is named by its real cause (a required extension, a malformed
//   data: URI, an image type it does not decode) instead of by what tinygltf trips over;
// - every feature that is read but not drawn gets one warning line (morph targets and their
//   default weights, KHR_texture_transform, KHR_materials_clearcoat).

#include <cstdint>
#include <set>
#include <string>
#include <vector>

namespace shadelab::geometry::gltf {

struct Preflight {
    // The file's JSON rewritten where a leniency needed it, else empty (use the file as it is);
    // only for a .gltf, as a .glb's JSON sits in a container.
    std::string rewrittenJson;
    std::set<int> skippedImages; // images of a type not decoded that no texture draws from
    std::vector<std::string> warnings;
};

// Throws GltfError (GltfModel.h) for what it refuses. JSON that does not parse is left to
// tinygltf, which says where.
Preflight preflight(const std::vector<std::uint8_t>& bytes, bool binary);

} // namespace shadelab::geometry::gltf
