// SPDX-License-Identifier: MIT
#pragma once
// MeshData: triangles as plain data, with no GL and no knowledge of shaders.
//
// A vertex is interleaved as the lecture lays it out (position, then normal), followed by the
// tangent and texture coordinate that the anisotropic models need. The GPU buffer is a copy of
// `vertices`, byte for byte, so the layout here *is* the vertex-buffer layout.

#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace shadelab::geometry {

struct Vertex {
    glm::vec3 position{0.0f};
    glm::vec3 normal{0.0f, 1.0f, 0.0f};  // unit length, object space
    glm::vec3 tangent{1.0f, 0.0f, 0.0f}; // unit length, orthogonal to normal
    glm::vec2 uv{0.0f};
};

struct MeshData {
    std::vector<Vertex> vertices;
    std::vector<std::uint32_t> indices; // three per triangle, counter-clockwise seen from outside

    std::size_t triangleCount() const { return indices.size() / 3; }
};

} // namespace shadelab::geometry
