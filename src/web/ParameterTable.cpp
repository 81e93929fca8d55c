// SPDX-License-Identifier: MIT
#include "web/ParameterTable.h"

namespace shadelab::web {

std::vector<const lighting::Parameter*> parametersOf(const lighting::ModelInfo& info) {
    std::vector<const lighting::Parameter*> out;
    for (std::string_view key : info.parameters) {
        if (const lighting::Parameter* p = lighting::findParameter(key)) {
            out.push_back(p);
        }
    }
    for (const lighting::Parameter& p : lighting::parameters()) {
        if (lighting::isSurfaceParameter(p)) {
            out.push_back(&p);
        }
    }
    return out;
}

} // namespace shadelab::web
