// SPDX-License-Identifier: MIT
#include "scene/LightTypeNames.h"

#include <array>
#include <utility>

namespace shadelab::scene {
namespace {

constexpr std::array<std::pair<LightType, std::string_view>, 4> names{{
    {LightType::Point, "point"},
    {LightType::Directional, "directional"},
    {LightType::Spot, "spot"},
    {LightType::Flashlight, "flashlight"},
}};

} // namespace

std::string_view lightTypeName(LightType type) {
    for (const auto& [each, name] : names) {
        if (each == type) {
            return name;
        }
    }
    return "point"; // unreachable: every enumerator has its row
}

std::optional<LightType> findLightType(std::string_view name) {
    for (const auto& [type, each] : names) {
        if (each == name) {
            return type;
        }
    }
    return std::nullopt;
}

} // namespace shadelab::scene
