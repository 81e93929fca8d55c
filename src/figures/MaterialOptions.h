// SPDX-License-Identifier: MIT
#pragma once
// Material parameters as command-line options (--h 40 --roughness 0.3 --rd 0.5,0.2,0.1 ...),
// for `shadelab plot lobe`, `compare` and `sweep`. The option names are the scene-file keys, with
// the same ranges as docs/scene-format.md, so what works in a scene works here.

#include <functional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "cli/Arguments.h"
#include "lighting/Material.h"

namespace shadelab::figures {

// One option per row of the parameter table (lighting/Parameters.h), ra included.
std::vector<cli::OptionSpec> materialOptions();
// "  --ra, --rd, --rs, ...\n": every option of materialOptions(), wrapped for a help text.
std::string materialOptionsHelp();

// A change to a material: the options given, applied over whatever the material was.
using MaterialEdit = std::function<void(lighting::Material&)>;

// The options given, checked now and applied later (to every material of a scene, for
// compare). Throws cli::UsageError naming the option, the allowed values and an example.
MaterialEdit parseMaterialEdit(const cli::Arguments& parsed);
// One parameter by its scene-file key, e.g. ("h", "40"), checked as its option would be;
// `option` names it in errors (sweep's --values). Throws cli::UsageError.
MaterialEdit parseParameterEdit(const std::string& key, const std::string& text,
                                const std::string& option);
// Whether `key` is a parameter that parseParameterEdit knows.
bool isMaterialParameter(const std::string& key);
std::vector<std::string> materialParameterNames();

// Starts from the defaults of LIGHTING.md and applies the options given.
lighting::Material parseMaterialOptions(const cli::Arguments& parsed);

// "h 32" or "alphaX 0.1, alphaY 0.4": the values of the parameters `model` reads other than
// the colours, for legends.
std::string describeParameters(lighting::ModelId model, const lighting::Material& material);
// What a figure's cell label shows (--labels params): every parameter `model` reads but the
// ambient and diffuse colours, e.g. "rs 0.05, nu 10, nv 100"; one that is 0 by default and
// still 0 (a feature left off) is left out.
std::string describeKeyParameters(lighting::ModelId model, const lighting::Material& material);
// "0.5" for a grey, "(0.385, 0.647, 0.812)" otherwise.
std::string describeColour(const glm::vec3& colour);

} // namespace shadelab::figures
