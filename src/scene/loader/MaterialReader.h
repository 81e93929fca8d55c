// SPDX-License-Identifier: MIT
#pragma once
// Reading a material object of the scene file, named or inline: its model, its shading and the
// parameters of the lighting models, each checked against its valid range, and its texture.

#include "lighting/Parameters.h"
#include "scene/Scene.h"
#include "scene/loader/TextureReader.h"
#include "scene/loader/Validator.h"

namespace shadelab::scene::loader {

SurfaceMaterial readMaterial(const Validator& check, const Node& node, TextureReader& textures);

// The parts that a material of a model file reads as a built-in's does (scene/loader/
// BrdfMaterialReader.cpp): one table row's value, the shading, and the texture, maps and
// uvScale (a texture sets rd to 1 unless the material gives rd).
void readParameter(const Validator& check, const lighting::Parameter& p, const Node& value,
                   lighting::Material& material);
lighting::Shading readShading(const Validator& check, const Node& node);
// The keys that every material takes whatever its model: model, shading, texture, uvScale,
// the maps and the surface rows (emissive, opacity...).
std::vector<std::string> keysOfEveryModel();
void readSurfaceTextures(const Validator& check, const Node& node, TextureReader& textures,
                         SurfaceMaterial& surface);
// A material whose "model" is a model file: the file's parameters are its keys, beside the
// surface rows, shading, texture, maps and uvScale (docs/scene-format.md).
SurfaceMaterial readBrdfMaterial(const Validator& check, const Node& node,
                                 std::shared_ptr<const lighting::ModelFile> file,
                                 TextureReader& textures);

} // namespace shadelab::scene::loader
