// SPDX-License-Identifier: MIT
#pragma once
// The viewer's controls as the page asks for them (docs/web.md, "The viewer's controls"),
// keys of shadelab_apply's JSON beside Describe.h's, each optional:
//   "select": an object's index, or null; with one selected, "model", "shading" and "values"
//   edit that object alone (its own material from then on);
//   "lightEdit": {"index", "type", "color", "position", "direction", "inner", "outer",
//   "attenuation", "castsShadows"}; "ambient": [r, g, b];
//   "environmentLight" (bool) and "environmentIntensity" (0-16): the sky's light;
//   "shadowMaps": {"size", "filter", "radius"}; "undo", "redo", "closeEdit" (true).
// Every one is a recorded edit of WebSession (undo and redo as the viewer's).

#include <nlohmann/json.hpp>

#include "web/WebSession.h"

namespace shadelab::web {

// Carries out the keys above and returns `changes` without those it used up.
nlohmann::json applyEdits(WebSession& session, nlohmann::json changes);
// The state of those controls: the selection, every light, ambient, the sky's intensity,
// the shadow maps, and how many edits there are to undo and redo.
nlohmann::json editState(const WebSession& session);

} // namespace shadelab::web
