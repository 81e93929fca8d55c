#pragma once
// Reading the shadow keys of the scene file (SCENE_FORMAT.md, "Shadows"): the top-level
// "shadowMaps" settings, and the rule that at most 4 lights cast shadows.

#include <vector>

#include "scene/Scene.h"
#include "scene/loader/Validator.h"

namespace shadelab::scene::loader {

ShadowMaps readShadowMaps(const Validator& check, const Node& node);

// Fails at the "castsShadows" of the fifth shadow-casting light of `list`, naming it.
void checkShadowLightCount(const Validator& check, const Node& list,
                           const std::vector<Light>& lights);

} // namespace shadelab::scene::loader
