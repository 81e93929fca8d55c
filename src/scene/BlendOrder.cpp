// SPDX-License-Identifier: MIT
#include "scene/BlendOrder.h"

#include <algorithm>

#include <glm/common.hpp>

namespace shadelab::scene {
namespace {

glm::vec3 boxCentre(const geometry::MeshData& mesh) {
    if (mesh.vertices.empty()) {
        return glm::vec3(0.0f);
    }
    glm::vec3 low = mesh.vertices.front().position, high = low;
    for (const geometry::Vertex& v : mesh.vertices) {
        low = glm::min(low, v.position);
        high = glm::max(high, v.position);
    }
    return 0.5f * (low + high);
}

} // namespace

bool isBlended(const Scene& scene, const Object& object) {
    return object.mesh && scene.materialOf(object).alphaMode == lighting::AlphaMode::Blend;
}

std::vector<std::size_t> blendOrder(const Scene& scene, const std::vector<glm::mat4>& world,
                                    const glm::mat4& view) {
    struct Entry {
        float depth;
        std::size_t object;
    };
    std::vector<Entry> entries;
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        if (isBlended(scene, scene.objects[i])) {
            const glm::vec4 centre = world[i] * glm::vec4(boxCentre(*scene.objects[i].mesh), 1.0f);
            entries.push_back({-(view * centre).z, i});
        }
    }
    // stable: equal depths draw in scene order, on the GPU and in the reference alike.
    std::stable_sort(entries.begin(), entries.end(),
                     [](const Entry& a, const Entry& b) { return a.depth > b.depth; });
    std::vector<std::size_t> order;
    for (const Entry& e : entries) {
        order.push_back(e.object);
    }
    return order;
}

} // namespace shadelab::scene
