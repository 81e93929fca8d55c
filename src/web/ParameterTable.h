#pragma once
// The page's sliders, from the lighting registry: for each model, the parameters it reads
// (lighting::ModelInfo::parameters), with their label, kind, slider range, LIGHTING.md's
// default and the preset's value. The page builds its controls from this list, exported to
// JavaScript as JSON (WebApi.cpp), so there is no second table in the page.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "lighting/Material.h"
#include "lighting/Registry.h"

namespace shadelab::web {

struct WebParameter {
    enum class Kind { Scalar, Color, Distribution };
    std::string_view key;   // the scene-file key, e.g. "h"
    std::string_view label; // as docs/lighting.md names it, e.g. "h shininess"
    Kind kind = Kind::Scalar;
    double min = 0.0, max = 1.0; // the slider's range (a colour: each channel)
    bool logarithmic = false;
    // Where the value lives in a Material: exactly one is set, by kind.
    float lighting::Material::*scalar = nullptr;
    glm::vec3 lighting::Material::*color = nullptr;
};

// The parameters `info` reads, in the registry's order.
//
// The one function through which the page sees the parameters: the rows of the parameter
// table (lighting/Parameters.h) that the model reads, with the rows' labels and slider ranges,
// which the viewer's panel uses too.
std::vector<WebParameter> parametersOf(const lighting::ModelInfo& info);

} // namespace shadelab::web
