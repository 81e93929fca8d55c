// SPDX-License-Identifier: MIT
#include "render/DrawList.h"

#include <algorithm>
#include <tuple>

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

bool drawTogether(const DrawItem& a, const DrawItem& b) {
    return a.program == b.program && a.material == b.material && a.texture == b.texture &&
           a.mesh == b.mesh && a.cullBackFaces == b.cullBackFaces;
}

} // namespace shadelab::render
