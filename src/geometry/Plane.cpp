#include "geometry/Meshes.h"

namespace shadelab::geometry {

MeshData makePlane() {
    MeshData mesh;
    const glm::vec3 up(0.0f, 1.0f, 0.0f), u(1.0f, 0.0f, 0.0f);
    mesh.vertices = {
        {{-1.0f, 0.0f, -1.0f}, up, u, {0.0f, 0.0f}},
        {{-1.0f, 0.0f, 1.0f}, up, u, {0.0f, 1.0f}},
        {{1.0f, 0.0f, 1.0f}, up, u, {1.0f, 1.0f}},
        {{1.0f, 0.0f, -1.0f}, up, u, {1.0f, 0.0f}},
    };
    mesh.indices = {0, 1, 2, 0, 2, 3};
    return mesh;
}

} // namespace shadelab::geometry
