// SPDX-License-Identifier: MIT
// The draw list's order (render/DrawList.h): groups of one program, material and texture stay
// together, and go front to back by their nearest member's far side, so that a ground plane
// that reaches behind everything is shaded last, where the objects on it already hide it.

#include <gtest/gtest.h>

#include <array>
#include <vector>

#include "render/DrawList.h"

using namespace shadelab;

namespace {

// Stand-ins for programs: only their addresses are compared, never what they point at.
std::array<int, 3> programStorage{};
render::LightingProgram* program(std::size_t i) {
    return reinterpret_cast<render::LightingProgram*>(&programStorage[i]);
}

render::DrawItem item(std::size_t object, std::size_t prog, float distance, float radius) {
    render::DrawItem d;
    d.program = program(prog);
    d.object = object;
    d.distance = distance;
    d.farDistance = distance + radius;
    return d;
}

std::vector<std::size_t> objectsInOrder(const std::vector<render::DrawItem>& items) {
    std::vector<std::size_t> order;
    for (const render::DrawItem& d : items) {
        order.push_back(d.object);
    }
    return order;
}

} // namespace

TEST(DrawOrder, AGroundThatReachesBehindEverythingIsDrawnLast) {
    // The ground comes first in the scene and its program's address is the lowest: before,
    // both put it first, and every object on it shaded its hidden pixels for nothing.
    std::vector<render::DrawItem> items = {item(0, 0, 7.9f, 35.0f), item(1, 1, 6.5f, 0.75f),
                                           item(2, 2, 11.0f, 2.0f)};
    render::sortDrawItems(items);
    EXPECT_EQ(objectsInOrder(items), (std::vector<std::size_t>{1, 2, 0}));
}

TEST(DrawOrder, AGroupStaysTogetherInTheOrderOfItsNearestMember) {
    // Objects 0 and 2 share a program (and material and texture): they are drawn one after the
    // other, from the nearer, and before object 1, whose far side is behind object 0's.
    std::vector<render::DrawItem> items = {item(0, 0, 4.0f, 1.0f), item(1, 1, 9.0f, 1.0f),
                                           item(2, 0, 30.0f, 1.0f)};
    render::sortDrawItems(items);
    EXPECT_EQ(objectsInOrder(items), (std::vector<std::size_t>{0, 2, 1}));
}

TEST(DrawOrder, EqualDistancesKeepTheScenesOrderWhateverTheAddresses) {
    // Four spheres around a light, seen from above: every distance is equal. Scene order decides,
    // not where the programs happen to live in memory.
    std::vector<render::DrawItem> items = {item(0, 2, 5.0f, 1.0f), item(1, 1, 5.0f, 1.0f),
                                           item(2, 0, 5.0f, 1.0f)};
    render::sortDrawItems(items);
    EXPECT_EQ(objectsInOrder(items), (std::vector<std::size_t>{0, 1, 2}));
}
