// SPDX-License-Identifier: MIT
#pragma once
// The light types' names as a scene file spells them (docs/scene-format.md, "Lights"): one list
// for the loader, the writer, the viewer's light panel and the page.

#include <optional>
#include <string_view>

#include "scene/Lights.h"

namespace shadelab::scene {

// "point", "directional", "spot" or "flashlight".
std::string_view lightTypeName(LightType type);
// The type a name spells, if any.
std::optional<LightType> findLightType(std::string_view name);

} // namespace shadelab::scene
