// SPDX-License-Identifier: MIT
#pragma once
// Reading one element of the scene file's "lights" list: a point or a directional light.

#include "scene/Lights.h"
#include "scene/loader/Validator.h"

namespace shadelab::scene::loader {

Light readLight(const Validator& check, const Node& node);

} // namespace shadelab::scene::loader
