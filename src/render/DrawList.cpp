// SPDX-License-Identifier: MIT
#include "render/DrawList.h"

#include <algorithm>
#include <tuple>

#include "render/MaterialBlock.h"

namespace shadelab::render {

void sortDrawItems(std::vector<DrawItem>& items) {
    // stable_sort: equal keys keep scene order, so the same scene always draws the same way.
    // Distance comes before the mesh: binding another VAO costs little next to shading a hidden
    // fragment, and where every tree is its own mesh, mesh first would undo front to back.
    std::stable_sort(items.begin(), items.end(), [](const DrawItem& a, const DrawItem& b) {
        return std::tie(a.program, a.material, a.texture, a.distance, a.mesh) <
               std::tie(b.program, b.material, b.texture, b.distance, b.mesh);
    });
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
    const auto [it, added] = ids_.emplace(std::move(key), static_cast<int>(ids_.size()));
    return it->second;
}

} // namespace shadelab::render
