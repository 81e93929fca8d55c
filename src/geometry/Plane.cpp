// SPDX-License-Identifier: MIT
#include "geometry/Meshes.h"

namespace shadelab::geometry {

MeshData makePlane() {
    MeshData mesh;
    const glm::vec3 up(0.0f, 1.0f, 0.0f), u(1.0f, 0.0f, 0.0f);
    // SCENE_FORMAT.md: u = (x + 1) / 2 and v = (1 - z) / 2, so seen from above with -z up
    // on the screen the image is upright.
    mesh.vertices = {
        {{-1.0f, 0.0f, -1.0f}, up, u, {0.0f, 1.0f}},
        {{-1.0f, 0.0f, 1.0f}, up, u, {0.0f, 0.0f}},
        {{1.0f, 0.0f, 1.0f}, up, u, {1.0f, 0.0f}},
        {{1.0f, 0.0f, -1.0f}, up, u, {1.0f, 1.0f}},
    };
    mesh.indices = {0, 1, 2, 0, 2, 3};
    return mesh;
}

} // namespace shadelab::geometry
