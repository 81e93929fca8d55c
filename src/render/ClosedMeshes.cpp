// SPDX-License-Identifier: MIT
#include "render/ClosedMeshes.h"

#include <sstream>

namespace shadelab::render {

bool isClosedMesh(const std::string& label) {
    std::istringstream in(label);
    std::string type;
    in >> type;
    if (type == "sphere" || type == "icosphere" || type == "torus" || type == "tree" ||
        type == "bush" || type == "cube") {
        return label.find(" cards") == std::string::npos; // leaf cards are open quads
    }
    if (type == "cylinder" || type == "cone") {
        return label.find(" open") == std::string::npos;
    }
    return false;
}

} // namespace shadelab::render
