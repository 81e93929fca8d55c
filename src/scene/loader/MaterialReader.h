#pragma once
// Reading a material object of the scene file, named or inline: its model, its shading and the
// parameters of the lighting models, each checked against its valid range.

#include "lighting/Material.h"
#include "scene/loader/Validator.h"

namespace shadelab::scene::loader {

lighting::Material readMaterial(const Validator& check, const Node& node);

} // namespace shadelab::scene::loader
