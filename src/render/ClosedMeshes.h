// SPDX-License-Identifier: MIT
#pragma once
// Which meshes are closed solids, by the key the scene's reader gives each built-in mesh
// ("sphere 48x31", "tree seed 7", "cylinder 32 open", ...). From outside a closed solid, its
// back faces always lie behind its front faces, so not rasterising them changes no pixel and
// halves the fragments it costs. A plane, a triangle, an open tube, the teapot (its lid does
// not close the body) and OBJ files may show their inside, so they are drawn two-sided.

#include <string>

namespace shadelab::render {

bool isClosedMesh(const std::string& label);

} // namespace shadelab::render
