// SPDX-License-Identifier: MIT
#pragma once
// Reading the scene-wide lighting settings: the shadow keys of the scene file (SCENE_FORMAT.md,
// "Shadows": the top-level "shadowMaps" settings, and the rule that at most 4 lights cast
// shadows) and the environment light (docs/scene-format.md, "Environment light").

#include <vector>

#include "scene/Scene.h"
#include "scene/loader/Validator.h"

namespace shadelab::scene::loader {

ShadowMaps readShadowMaps(const Validator& check, const Node& node);

// "environmentLight": {"intensity": 1}. `hasSky` says whether the file has a sky to light with.
EnvironmentLight readEnvironmentLight(const Validator& check, const Node& node, bool hasSky);

// Fails at the "castsShadows" of the fifth shadow-casting light of `list`, naming it.
void checkShadowLightCount(const Validator& check, const Node& list,
                           const std::vector<Light>& lights);

} // namespace shadelab::scene::loader
