// SPDX-License-Identifier: MIT
#pragma once
// The text of `shadelab models`: every lighting model with the parameters it reads, their
// defaults and its preset, then every row of the parameter table (lighting/Parameters.h).
// Made from the registry and the table alone, so a new model or parameter shows by itself.

#include <string>

namespace shadelab::cli {

std::string modelsListing();

} // namespace shadelab::cli
