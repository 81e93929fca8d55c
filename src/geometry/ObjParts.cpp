// SPDX-License-Identifier: MIT
// Cutting a model's mesh into its parts (see ObjModel.h).

#include <cstdint>
#include <limits>
#include <stdexcept>

#include "geometry/ObjModel.h"

namespace shadelab::geometry {

std::vector<ObjPart> splitParts(MeshData whole, const std::vector<std::uint32_t>& triangleParts,
                                const std::vector<ObjPartKey>& keys) {
    if (triangleParts.size() != whole.triangleCount()) {
        throw std::runtime_error("the model has " + std::to_string(whole.triangleCount()) +
                                 " triangles but " + std::to_string(triangleParts.size()) +
                                 " part entries");
    }
    std::vector<std::size_t> triangles(keys.size(), 0);
    for (const std::uint32_t part : triangleParts) {
        if (part >= keys.size()) {
            throw std::runtime_error("a triangle names part " + std::to_string(part) + " of " +
                                     std::to_string(keys.size()));
        }
        ++triangles[part];
    }
    std::vector<ObjPart> parts;
    // The common case, one part: no copy at all.
    if (keys.size() == 1) {
        parts.push_back({keys[0], std::move(whole)});
        return parts;
    }
    // Each part's slot in `parts`, and its triangles gathered in file order (a counting sort):
    // parts are then filled one at a time, so one stamp per vertex says whether the part being
    // filled has it yet, and a vertex that two parts share is copied into each once.
    constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();
    std::vector<std::uint32_t> slot(keys.size(), none);
    std::vector<std::size_t> begin;
    std::size_t offset = 0;
    for (std::size_t k = 0; k < keys.size(); ++k) {
        if (triangles[k] > 0) {
            slot[k] = static_cast<std::uint32_t>(parts.size());
            parts.push_back({keys[k], {}});
            begin.push_back(offset);
            offset += triangles[k];
        }
    }
    begin.push_back(offset);
    std::vector<std::size_t> order(triangleParts.size());
    std::vector<std::size_t> next(begin.begin(), begin.end() - 1);
    for (std::size_t t = 0; t < triangleParts.size(); ++t) {
        order[next[slot[triangleParts[t]]]++] = t;
    }
    std::vector<std::uint32_t> remap(whole.vertices.size(), 0);
    std::vector<std::uint32_t> stamp(whole.vertices.size(), none);
    for (std::uint32_t owner = 0; owner < parts.size(); ++owner) {
        MeshData& mesh = parts[owner].mesh;
        mesh.indices.reserve(3 * (begin[owner + 1] - begin[owner]));
        for (std::size_t i = begin[owner]; i < begin[owner + 1]; ++i) {
            for (std::size_t c = 0; c < 3; ++c) {
                const std::uint32_t v = whole.indices[3 * order[i] + c];
                if (stamp[v] != owner) {
                    stamp[v] = owner;
                    remap[v] = static_cast<std::uint32_t>(mesh.vertices.size());
                    mesh.vertices.push_back(whole.vertices[v]);
                }
                mesh.indices.push_back(remap[v]);
            }
        }
    }
    return parts;
}

} // namespace shadelab::geometry
