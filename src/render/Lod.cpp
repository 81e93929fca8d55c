#include "render/Lod.h"

#include <algorithm>
#include <limits>

#include <glm/geometric.hpp>

namespace shadelab::render {

float projectedRadiusPixels(const BoundingSphere& world, const glm::vec3& eye,
                            const glm::mat4& projection, int viewportHeight) {
    const float distance = glm::length(world.centre - eye);
    if (distance <= world.radius) {
        return std::numeric_limits<float>::infinity();
    }
    return world.radius / distance * projection[1][1] * 0.5f * static_cast<float>(viewportHeight);
}

int chooseLevel(float radiusPixels, int levels) {
    int level = 0;
    while (level < 3 && radiusPixels < lodThresholdsPixels[level]) {
        ++level;
    }
    return std::min(level, std::max(levels, 1) - 1);
}

} // namespace shadelab::render
