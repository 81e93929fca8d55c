// SPDX-License-Identifier: MIT
#pragma once
// The scenes of the pitfalls figures: the JSON files of scenes/pitfalls/, embedded at build
// time like the built-in scenes, so a teacher can open, render and change each one as an
// ordinary scene file. They are not listed by `shadelab scenes`: each exists for its figure.

#include <string_view>

#include "scene/Scene.h"

namespace shadelab::figures {

// scenes/pitfalls/NAME.json, loaded. Throws std::logic_error for a name that is not there
// (a mistake in this program, not in any input).
scene::Scene pitfallScene(std::string_view name);

} // namespace shadelab::figures
