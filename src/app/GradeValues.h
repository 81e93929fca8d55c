// SPDX-License-Identifier: MIT
#pragma once
// --values '{"h": 40}': MODEL's defaults with the values a teacher gives, checked against the
// parameter table (lighting/Parameters.h) as a scene file's keys are.

#include <string>

#include "lighting/Material.h"

namespace shadelab::app {

// Throws cli::UsageError naming the key, what it must be, and a did-you-mean.
lighting::Material gradeValues(lighting::ModelId model, const std::string& json);

} // namespace shadelab::app
