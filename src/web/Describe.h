// SPDX-License-Identifier: MIT
#pragma once
// The page's view of a WebSession as JSON: describe() lists what the controls offer (every
// built-in scene, every model with its parameters from the registry, the shading modes and
// tone curves) and the current state; apply() takes changes in the same words.
//
// apply() keys, each optional: "scene" (a built-in's name), "model" and "shading" (a name, or
// null for the scene's own), "preset" (bool), "values" ({key: [numbers]}, merged; a new model
// clears them), "light" ([x, y, z]), "exposure" (EV), "tonemap" (a name), "term" (a name,
// docs/lighting.md "Term views"), "flashlight" and
// "skyAnchor" (true toggles), "lod" (bool: coarser meshes far away), "time" (seconds), "playing"
// (bool), "speed" (times real time). An unknown name throws, naming the key and what it accepts.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "web/WebSession.h"

namespace shadelab::web {

nlohmann::json describe(WebSession& session);
// A slider's value as the page sends it, held to the row's range, as a scene file's would be.
std::vector<float> checkedValue(const std::string& key, const std::vector<float>& value);
void apply(WebSession& session, const nlohmann::json& changes);
// {"pixel", "object", "index", "position"}, as a line of `shadelab pick`.
nlohmann::json pickJson(WebSession& session, int x, int y);

} // namespace shadelab::web
