// SPDX-License-Identifier: MIT
// Trees: a broadleaf (lumpy crowns on a trunk) or a conifer (stacked cones), chosen by the seed.

#include <algorithm>
#include <cmath>
#include <numbers>

#include "geometry/PlantParts.h"
#include "geometry/Plants.h"

namespace shadelab::geometry {
namespace {

// The cards of one crown or tier: fewer at the coarser levels, like every other part.
int cardCount(int full, int detail) {
    return std::max(4, full >> std::max(detail, 0));
}

// A crown, or its leaf cards. The crown's random bulge is drawn either way, so that the
// tree's later draws (the other crowns' places) stay those of the same seed without cards.
void canopy(Random& random, Random* cards, MeshData& tree, const glm::vec3& centre,
            const glm::vec3& radii, int detail) {
    const MeshData crown = plants::crown(random, centre, radii, plantSubdivisions(2, detail));
    plants::append(tree,
                   cards ? plants::leafCards(*cards, centre, radii, cardCount(64, detail)) : crown);
}

void broadleaf(Random& random, Random* cards, MeshData& tree, int detail) {
    const float trunkHeight = random.between(0.55, 0.9);
    const float trunkRadius = random.between(0.07, 0.11);
    const float crownRadius = random.between(0.55, 0.75);
    // The trunk goes on into the crown, so no gap shows between them.
    plants::append(tree, plants::stem({0, 0, 0}, {0, 1, 0}, trunkHeight + 0.4f * crownRadius,
                                      trunkRadius, 0.6f * trunkRadius, plantSlices(10, detail, 4)));
    const glm::vec3 top(0.0f, trunkHeight + 0.55f * crownRadius, 0.0f);
    canopy(random, cards, tree, top, crownRadius * glm::vec3(1.0f, random.between(0.8, 1.0), 1.0f),
           detail);
    const int extra = random.integer(2, 3);
    for (int i = 0; i < extra; ++i) {
        // Spread round the trunk, a turn apart with some wobble, so no two crowns coincide.
        const float angle =
            static_cast<float>(2.0 * std::numbers::pi * i / extra) + random.between(-0.5, 0.5);
        const float distance = crownRadius * random.between(0.45, 0.7);
        const float height = trunkHeight + crownRadius * random.between(0.1, 0.7);
        const float radius = crownRadius * random.between(0.55, 0.75);
        const glm::vec3 centre(distance * std::sin(angle), height, distance * std::cos(angle));
        canopy(random, cards, tree, centre,
               radius * glm::vec3(1.0f, random.between(0.8, 1.0), 1.0f), detail);
    }
}

void conifer(Random& random, Random* cards, MeshData& tree, int detail) {
    const float trunkHeight = random.between(0.25, 0.45);
    const float trunkRadius = random.between(0.06, 0.09);
    const float canopyHeight = random.between(1.6, 2.2);
    const float baseRadius = random.between(0.55, 0.75);
    const int tiers = random.integer(3, 5);
    const float step = canopyHeight / static_cast<float>(tiers + 1);
    plants::append(tree, plants::stem({0, 0, 0}, {0, 1, 0}, trunkHeight + 0.5f * step, trunkRadius,
                                      0.7f * trunkRadius, plantSlices(10, detail, 4)));
    for (int i = 0; i < tiers; ++i) {
        // Each cone is two steps tall, so it overlaps the next and hides its base.
        const float shrink = static_cast<float>(tiers - i) / static_cast<float>(tiers);
        const float radius = baseRadius * (0.25f + 0.75f * shrink) * random.between(0.9, 1.05);
        const float baseY = trunkHeight + static_cast<float>(i) * step;
        const float height = 2.0f * step * random.between(0.9, 1.1);
        plants::append(
            tree, cards ? plants::coneCards(*cards, baseY, height, radius, cardCount(40, detail))
                        : plants::tier(baseY, height, radius, plantSlices(20, detail, 6)));
    }
}

} // namespace

int plantSlices(int full, int detail, int least) {
    return std::max(least, full >> std::max(detail, 0));
}

int plantSubdivisions(int full, int detail) {
    return std::max(0, full - std::max(detail, 0));
}

MeshData makeTree(const TreeDesc& desc) {
    Random random(desc.seed);
    // The cards' own draws, so the tree's shape does not depend on them.
    Random cardRandom(desc.seed ^ 0x9e3779b9u);
    Random* cards = desc.leafCards ? &cardRandom : nullptr;
    MeshData tree;
    // About a third of the trees are conifers, which makes a forest look like one.
    if (random.unit() < 0.35) {
        conifer(random, cards, tree, desc.detail);
    } else {
        broadleaf(random, cards, tree, desc.detail);
    }
    plants::standInUnitCube(tree);
    return tree;
}

} // namespace shadelab::geometry
