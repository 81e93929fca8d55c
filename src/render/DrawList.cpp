// SPDX-License-Identifier: MIT
#include "render/DrawList.h"

#include <algorithm>
#include <map>
#include <tuple>

namespace shadelab::render {

void sortDrawItems(std::vector<DrawItem>& items) {
    // Draws that share program, material and texture stay together (few switches, and runs
    // to instance), and the groups go front to back by their nearest member's far side: a
    // ground plane that reaches behind everything is drawn last, so the depth test rejects its
    // hidden fragments before they are shaded. Groups used to follow the programs' addresses,
    // which put the ground anywhere (docs/performance.md, "The materials scene").
    using Group = std::tuple<const LightingProgram*, scene::MaterialId, const gl::Texture*>;
    struct GroupOrder {
        float nearestFarSide;
        std::size_t firstObject; // equal distances: scene order, never addresses
    };
    std::map<Group, GroupOrder> order;
    for (const DrawItem& item : items) {
        const auto [it, added] = order.emplace(Group(item.program, item.material, item.texture),
                                               GroupOrder{item.farDistance, item.object});
        it->second.nearestFarSide = std::min(it->second.nearestFarSide, item.farDistance);
        it->second.firstObject = std::min(it->second.firstObject, item.object);
    }
    // Within a group, front to back by centre; distance comes before the mesh: binding another
    // VAO costs little next to shading a hidden fragment, and where every tree is its own mesh,
    // mesh first would undo front to back.
    const auto key = [&order](const DrawItem& d) {
        const GroupOrder& g = order.at(Group(d.program, d.material, d.texture));
        return std::tuple(g.nearestFarSide, g.firstObject, d.distance, d.mesh);
    };
    std::stable_sort(items.begin(), items.end(),
                     [&](const DrawItem& a, const DrawItem& b) { return key(a) < key(b); });
}

bool drawTogether(const DrawItem& a, const DrawItem& b) {
    return a.program == b.program && a.material == b.material && a.texture == b.texture &&
           a.mesh == b.mesh && a.cullBackFaces == b.cullBackFaces;
}

} // namespace shadelab::render
