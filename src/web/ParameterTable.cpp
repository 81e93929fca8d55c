#include "web/ParameterTable.h"

#include "lighting/Parameters.h"

namespace shadelab::web {

std::vector<WebParameter> parametersOf(const lighting::ModelInfo& info) {
    std::vector<WebParameter> out;
    for (std::string_view key : info.parameters) {
        const lighting::Parameter* p = lighting::findParameter(key);
        if (p == nullptr) {
            continue;
        }
        WebParameter w;
        w.key = p->key;
        w.label = p->label;
        w.kind = p->kind == lighting::ParameterKind::Colour   ? WebParameter::Kind::Color
                 : p->kind == lighting::ParameterKind::Choice ? WebParameter::Kind::Distribution
                                                              : WebParameter::Kind::Scalar;
        // The row's slider; a colour's sliders go 0..1 a channel, as the row's default says.
        w.min = p->slider.min;
        w.max = p->slider.max;
        w.logarithmic = p->slider.logarithmic;
        w.scalar = p->scalar;
        w.color = p->colour;
        out.push_back(w);
    }
    return out;
}

} // namespace shadelab::web
