// SPDX-License-Identifier: MIT
#include "geometry/Meshes.h"

namespace shadelab::geometry {

MeshData makeTriangle() {
    // The lecture's first triangle. Its sample lists the corners clockwise; here they are
    // counter-clockwise so the triangle faces +z like every other mesh faces outward.
    MeshData mesh;
    const glm::vec3 n(0.0f, 0.0f, 1.0f), t(1.0f, 0.0f, 0.0f);
    mesh.vertices = {
        {{0.0f, 0.5f, 0.0f}, n, t, {0.5f, 1.0f}},
        {{-0.5f, -0.5f, 0.0f}, n, t, {0.0f, 0.0f}},
        {{0.5f, -0.5f, 0.0f}, n, t, {1.0f, 0.0f}},
    };
    mesh.indices = {0, 1, 2};
    return mesh;
}

} // namespace shadelab::geometry
