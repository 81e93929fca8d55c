// SPDX-License-Identifier: MIT
// Bushes: short leaning stems under a low cluster of crowns.

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "geometry/PlantParts.h"
#include "geometry/Plants.h"

namespace shadelab::geometry {

MeshData makeBush(const BushDesc& desc) {
    // A different stream from a tree of the same seed, so a bush is not a squat copy of one.
    Random random(desc.seed ^ 0x9e3779b9u);
    MeshData bush;
    const float radius = random.between(0.45, 0.6);
    const int stems = random.integer(2, 3);
    for (int i = 0; i < stems; ++i) {
        const float angle =
            static_cast<float>(2.0 * std::numbers::pi * i / stems) + random.between(-0.4, 0.4);
        const float lean = random.between(0.1, 0.35);
        const glm::vec3 up(std::sin(lean) * std::sin(angle), std::cos(lean),
                           std::sin(lean) * std::cos(angle));
        const glm::vec3 base(0.08f * std::sin(angle), 0.0f, 0.08f * std::cos(angle));
        const float r = random.between(0.03, 0.045);
        plants::append(bush,
                       plants::stem(base, glm::normalize(up), radius * random.between(0.8, 1.1), r,
                                    0.6f * r, plantSlices(6, desc.detail, 3)));
    }
    // One large crown in the middle, finer since it is the most seen; smaller ones round it.
    plants::append(bush, plants::crown(random, {0.0f, 0.9f * radius, 0.0f},
                                       radius * glm::vec3(1.0f, 0.75f, 1.0f),
                                       plantSubdivisions(2, desc.detail)));
    const int extra = random.integer(2, 4);
    for (int i = 0; i < extra; ++i) {
        const float angle =
            static_cast<float>(2.0 * std::numbers::pi * i / extra) + random.between(-0.6, 0.6);
        const float distance = radius * random.between(0.5, 0.9);
        const float r = radius * random.between(0.5, 0.75);
        // High enough that even its largest bulge (+16%) stays above the stems' feet.
        const float height = 0.8f * r * 1.2f + radius * random.between(0.05, 0.3);
        const glm::vec3 centre(distance * std::sin(angle), height, distance * std::cos(angle));
        plants::append(bush, plants::crown(random, centre, r * glm::vec3(1.0f, 0.8f, 1.0f),
                                           plantSubdivisions(1, desc.detail)));
    }
    plants::standInUnitCube(bush);
    return bush;
}

} // namespace shadelab::geometry
