// SPDX-License-Identifier: MIT
#include "render/Lod.h"

#include <algorithm>
#include <limits>
#include <memory>

#include <glm/geometric.hpp>

#include "geometry/MeshDistance.h"

namespace shadelab::render {

float projectedRadiusPixels(const BoundingSphere& world, const glm::vec3& eye,
                            const glm::mat4& projection, int viewportHeight) {
    const float distance = glm::length(world.centre - eye);
    if (distance <= world.radius) {
        return std::numeric_limits<float>::infinity();
    }
    return world.radius / distance * projection[1][1] * 0.5f * static_cast<float>(viewportHeight);
}

float nearestRadiusPixels(const BoundingSphere& world, const glm::vec3& eye,
                          const glm::mat4& projection, int viewportHeight) {
    const float distance = glm::length(world.centre - eye);
    if (distance <= world.radius) {
        return std::numeric_limits<float>::infinity();
    }
    return world.radius / (distance - world.radius) * projection[1][1] * 0.5f *
           static_cast<float>(viewportHeight);
}

std::vector<float>
relativeLevelErrors(const geometry::MeshData& full,
                    std::span<const std::shared_ptr<const geometry::MeshData>> coarser,
                    float radius) {
    std::vector<float> errors{0.0f};
    const float scale = std::max(radius, 1e-12f);
    for (const auto& level : coarser) {
        errors.push_back(geometry::meshDistance(*level, full) / scale);
    }
    return errors;
}

int chooseLevel(std::span<const float> errorPixels) {
    int level = 0;
    for (std::size_t k = 1; k < errorPixels.size(); ++k) {
        if (errorPixels[k] < maxLodErrorPixels) {
            level = static_cast<int>(k);
        }
    }
    return level;
}

} // namespace shadelab::render
