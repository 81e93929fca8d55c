// SPDX-License-Identifier: MIT
#pragma once
// The page's controls, from the parameter table (lighting/Parameters.h): for each model, the
// rows it reads and then the surface rows every model reads (emission, normal strength,
// opacity, alpha mode and cutoff), with their labels, kinds, slider ranges and choices. The
// page builds its controls from this list, exported to JavaScript as JSON (Describe.cpp), so
// there is no second table in the page, and a new row appears there with no code of its own.

#include <vector>

#include "lighting/Parameters.h"
#include "lighting/Registry.h"

namespace shadelab::web {

// The rows `info` shows: the model's own in the table's order, then the surface rows.
//
// The one function through which the page sees the parameters; the viewer's panel shows the
// same rows in the same order.
std::vector<const lighting::Parameter*> parametersOf(const lighting::ModelInfo& info);

} // namespace shadelab::web
