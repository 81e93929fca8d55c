// SPDX-License-Identifier: MIT
#pragma once
// Reading a material object of the scene file, named or inline: its model, its shading and the
// parameters of the lighting models, each checked against its valid range, and its texture.

#include "scene/Scene.h"
#include "scene/loader/TextureReader.h"
#include "scene/loader/Validator.h"

namespace shadelab::scene::loader {

SurfaceMaterial readMaterial(const Validator& check, const Node& node, TextureReader& textures);

} // namespace shadelab::scene::loader
