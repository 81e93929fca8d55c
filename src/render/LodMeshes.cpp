// SPDX-License-Identifier: MIT
#include "render/LodMeshes.h"

#include <algorithm>
#include <sstream>

#include "geometry/Meshes.h"

namespace shadelab::render {
namespace {

using Levels = std::vector<std::shared_ptr<const geometry::MeshData>>;

template <typename Make> Levels build(int count, Make make) {
    Levels levels;
    for (int level = 1; level <= count; ++level) {
        levels.push_back(std::make_shared<const geometry::MeshData>(make(level)));
    }
    return levels;
}

// Halved once per level, never below `least`.
int halved(int full, int level, int least) {
    return std::max(least, full >> level);
}

} // namespace

Levels coarserLevels(const std::string& label) {
    std::istringstream in(label);
    std::string type;
    in >> type;
    if (type == "sphere") {
        int slices = 0, stacks = 0;
        char x = 0;
        if (!(in >> slices >> x >> stacks) || slices < 12) {
            return {};
        }
        return build(3, [=](int level) {
            return geometry::makeSphere(
                {.slices = halved(slices, level, 6), .stacks = halved(stacks, level, 4)});
        });
    }
    if (type == "icosphere") {
        int subdivisions = 0;
        if (!(in >> subdivisions) || subdivisions < 2) {
            return {};
        }
        return build(std::min(3, subdivisions - 1), [=](int level) {
            return geometry::makeIcosphere({.subdivisions = subdivisions - level});
        });
    }
    if (type == "torus") {
        geometry::TorusDesc d;
        char x = 0, slash = 0;
        if (!(in >> d.rings >> x >> d.sides >> d.majorRadius >> slash >> d.minorRadius) ||
            d.rings < 12) {
            return {};
        }
        return build(2, [=](int level) {
            geometry::TorusDesc coarse = d;
            coarse.rings = halved(d.rings, level, 6);
            coarse.sides = halved(d.sides, level, 4);
            return geometry::makeTorus(coarse);
        });
    }
    if (type == "tree" || type == "bush") {
        std::string seedWord;
        std::uint32_t seed = 0;
        if (!(in >> seedWord >> seed)) {
            return {};
        }
        std::string cardsWord;
        const bool cards = (in >> cardsWord) && cardsWord == "cards"; // TreeDesc::leafCards
        return build(2, [=](int level) {
            return type == "tree"
                       ? geometry::makeTree({.seed = seed, .detail = level, .leafCards = cards})
                       : geometry::makeBush({.seed = seed, .detail = level});
        });
    }
    if (type == "teapot") {
        int tessellation = 0;
        if (!(in >> tessellation) || tessellation < 4) {
            return {};
        }
        return build(2, [=](int level) {
            return geometry::makeTeapot({.tessellation = halved(tessellation, level, 2)});
        });
    }
    return {};
}

} // namespace shadelab::render
