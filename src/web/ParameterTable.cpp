#include "web/ParameterTable.h"

#include <array>

namespace shadelab::web {

namespace {

using M = lighting::Material;
using K = WebParameter::Kind;

// The ranges are the viewer panel's (viewer/ViewerPanel.cpp), which the course uses; colours
// go to 1, which the page's colour sliders show as an HDR-free 0..1 per channel.
const std::array<WebParameter, 14> every{{
    {"ra", "ra ambient", K::Color, 0, 1, false, nullptr, &M::ra},
    {"rd", "rd diffuse", K::Color, 0, 1, false, nullptr, &M::rd},
    {"rs", "rs specular", K::Color, 0, 1, false, nullptr, &M::rs},
    {"h", "h shininess", K::Scalar, 0, 512, true, &M::h, nullptr},
    {"roughness", "roughness m", K::Scalar, 0.01, 1, false, &M::roughness, nullptr},
    {"f0", "f0 Fresnel", K::Color, 0, 1, false, nullptr, &M::f0},
    {"distribution", "distribution", K::Distribution, 0, 1, false, nullptr, nullptr},
    {"smoothness", "smoothness s", K::Scalar, 0, 1, false, &M::smoothness, nullptr},
    {"metalness", "metalness m", K::Scalar, 0, 1, false, &M::metalness, nullptr},
    {"transparency", "transparency t", K::Scalar, 0, 1, false, &M::transparency, nullptr},
    {"alphaX", "alphaX", K::Scalar, 0.01, 1, false, &M::alphaX, nullptr},
    {"alphaY", "alphaY", K::Scalar, 0.01, 1, false, &M::alphaY, nullptr},
    {"nu", "nu", K::Scalar, 0, 1000, true, &M::nu, nullptr},
    {"nv", "nv", K::Scalar, 0, 1000, true, &M::nv, nullptr},
}};

} // namespace

std::vector<WebParameter> parametersOf(const lighting::ModelInfo& info) {
    std::vector<WebParameter> out;
    for (std::string_view key : info.parameters) {
        for (const WebParameter& p : every) {
            if (p.key == key) {
                out.push_back(p);
            }
        }
    }
    return out;
}

} // namespace shadelab::web
