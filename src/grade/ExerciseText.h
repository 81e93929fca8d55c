// SPDX-License-Identifier: MIT
#pragma once
// `shadelab exercise MODEL`'s starter file: MODEL's parameters declared with the built-in's
// names, ranges and defaults, its formula in docs/lighting.md's words, and a lighting() to
// write (docs/exercises.md).

#include <string>

#include "lighting/Material.h"

namespace shadelab::grade {

std::string exerciseStarter(lighting::ModelId model);

} // namespace shadelab::grade
