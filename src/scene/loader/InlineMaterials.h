// SPDX-License-Identifier: MIT
#pragma once
// The unnamed materials a scene file's objects and model files bring, each once: two inline
// materials written alike (or two OBJ parts of one MTL material) are one entry of the scene's
// MaterialTable, so the draw list can draw them as one run, until an edit of one object gives
// it a copy of its own (scene/SceneEdits.h). The writer writes an unnamed entry inline for
// every object that holds it, so the file reads back the same.

#include <cstddef>
#include <unordered_map>

#include "scene/MaterialTable.h"

namespace shadelab::scene::loader {

class InlineMaterials {
public:
    // The unnamed entry of `table` equal to `material`, added if there is none.
    MaterialId add(MaterialTable& table, SurfaceMaterial material);

private:
    std::unordered_multimap<std::size_t, MaterialId> byHash_; // the entries this one added
};

} // namespace shadelab::scene::loader
