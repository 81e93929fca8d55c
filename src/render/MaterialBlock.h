// SPDX-License-Identifier: MIT
#pragma once
// The material's uniforms as one std140 block, MaterialBlock at binding 2, laid out from the
// parameter table (lighting/Parameters.h): the GLSL declaration, the byte offsets and the
// packing all come from its rows, so the C++ and the GLSL cannot disagree and a new parameter
// needs no edit here. Uploaded in one piece by LightingProgram::setMaterial.
// No GL here: layout and packing are plain data, testable without a context.

#include <cstddef>
#include <string>
#include <vector>

#include "lighting/Material.h"

namespace shadelab::render {

inline constexpr unsigned materialBlockBinding = 2;

// Where each row of lighting::parameters() sits in the block, and the block's size, by the
// std140 rules for a struct member: a vec3 is aligned to 16 bytes and takes 12, a float or an
// int to 4, and the struct is rounded up to a multiple of 16.
struct MaterialBlockLayout {
    std::vector<std::size_t> offsets; // one per parameter, in the table's order
    std::size_t sizeInBytes = 0;
};
const MaterialBlockLayout& materialBlockLayout();

// The block's bytes for `material`: colours as vec3, scalars as float, choices as int.
std::vector<std::byte> packMaterial(const lighting::Material& material);

// The GLSL of the block: `struct MaterialParams { vec3 ra; ... };` (which the models' functions
// take) and `layout(std140) uniform MaterialBlock { MaterialParams uMaterial; };`. The composer
// puts it before shaders/models.glsl.
std::string materialBlockGlsl();

} // namespace shadelab::render
