// SPDX-License-Identifier: MIT
#include "render/DrawList.h"

#include <cstdint>

#include <algorithm>
#include <map>
#include <tuple>

#include "render/MaterialBlock.h"

namespace shadelab::render {

void sortDrawItems(std::vector<DrawItem>& items) {
    // Draws that share program, material and texture stay together (few switches, and runs
    // to instance), and the groups go front to back by their nearest member's far side: a
    // ground plane that reaches behind everything is drawn last, so the depth test rejects its
    // hidden fragments before they are shaded. Groups used to follow the programs' addresses,
    // which put the ground anywhere (docs/performance.md, "The materials scene").
    using Group = std::tuple<const LightingProgram*, int, const gl::Texture*>;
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

bool drawTogether(const DrawItem& a, const DrawItem& b, const std::vector<scene::Object>& objects) {
    return a.program == b.program && a.material == b.material && a.texture == b.texture &&
           a.mesh == b.mesh && a.cullBackFaces == b.cullBackFaces &&
           objects[a.object].texture.uvScale == objects[b.object].texture.uvScale &&
           objects[a.object].maps == objects[b.object].maps;
}

int MaterialIds::of(const lighting::Material& m) {
    // The bytes the shader would receive, so two materials share an id exactly when they would
    // draw alike; the table (lighting/Parameters.h) decides what those bytes are.
    const std::vector<std::byte> block = packMaterial(m);
    Key key(reinterpret_cast<const char*>(block.data()), block.size());
    key += static_cast<char>(m.model);
    key += static_cast<char>(m.shading);
    if (m.file) {
        // A model file's values reach the shader as uniforms, beside the block.
        const auto address = reinterpret_cast<std::uintptr_t>(m.file.get());
        key.append(reinterpret_cast<const char*>(&address), sizeof address);
        key.append(reinterpret_cast<const char*>(m.fileValues.data()),
                   m.fileValues.size() * sizeof(glm::vec3));
    }
    const auto [it, added] = ids_.emplace(std::move(key), static_cast<int>(ids_.size()));
    return it->second;
}

} // namespace shadelab::render
