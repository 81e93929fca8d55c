// SPDX-License-Identifier: MIT
#include "scene/loader/InlineMaterials.h"

#include <functional>

#include "lighting/Parameters.h"

namespace shadelab::scene::loader {
namespace {

std::size_t combine(std::size_t seed, std::size_t value) {
    return seed ^ (value + 0x9e3779b97f4a7c15ull + (seed << 6) + (seed >> 2));
}

// Over what tells materials apart most often; equality is checked after, so a collision only
// costs a comparison.
std::size_t hashOf(const SurfaceMaterial& m) {
    std::size_t h = combine(static_cast<std::size_t>(m.params.model),
                            static_cast<std::size_t>(m.params.shading));
    for (const lighting::Parameter& p : lighting::parameters()) {
        const glm::vec3 v = lighting::valueOf(p, m.params);
        for (int k = 0; k < 3; ++k) {
            h = combine(h, std::hash<float>{}(v[k]));
        }
    }
    h = combine(h, std::hash<const void*>{}(m.params.file.get()));
    return combine(h, std::hash<const void*>{}(m.texture.texture.get()));
}

} // namespace

MaterialId InlineMaterials::add(MaterialTable& table, SurfaceMaterial material) {
    const std::size_t hash = hashOf(material);
    const auto [first, last] = byHash_.equal_range(hash);
    for (auto it = first; it != last; ++it) {
        if (table[it->second] == material) {
            return it->second;
        }
    }
    const MaterialId id = table.add(std::move(material));
    byHash_.emplace(hash, id);
    return id;
}

} // namespace shadelab::scene::loader
