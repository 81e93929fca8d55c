// SPDX-License-Identifier: MIT
#pragma once
// Reading an object's "transform": the list of translate, scale, rotate, spin and bezier steps.

#include "scene/Transform.h"
#include "scene/loader/Validator.h"

namespace shadelab::scene::loader {

Transform readTransform(const Validator& check, const Node& node);

} // namespace shadelab::scene::loader
