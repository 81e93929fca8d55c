// SPDX-License-Identifier: MIT
#pragma once
// A material's maps on the GPU (docs/lighting.md, "Maps"): which of them a program compiles
// in (ShaderVariant::maps), the #defines that say so, and the texture units they are bound to.
// Normal, specular, roughness and occlusion maps change the lighting and act in Phong shading
// only; the emissive map and the emissive colour act in every mode.

#include <cstdint>
#include <string>

#include "gl/Api.h"
#include "lighting/Material.h"
#include "scene/Scene.h"

namespace shadelab::render {

namespace mapBit {
inline constexpr std::uint8_t normal = 1;
inline constexpr std::uint8_t specular = 2;
inline constexpr std::uint8_t roughness = 4;
inline constexpr std::uint8_t occlusion = 8;
inline constexpr std::uint8_t lighting = normal | specular | roughness | occlusion;
inline constexpr std::uint8_t emissiveMap = 16;
inline constexpr std::uint8_t emission = 32; // the EMISSIVE sum: a non-zero emissive colour
} // namespace mapBit

// The bits of an object's program: its maps (the lighting ones only in Phong shading) and
// whether it emits.
std::uint8_t mapBitsOf(const scene::SurfaceMaterial& surface);

// mapBitsOf, or with `mapsOn` false (RendererOptions::surfaceMaps) only the emission bit: the
// bits a frame actually draws with. A term view without the emissive part (lighting/Terms.h)
// draws no emission, so its programs compile none.
std::uint8_t mapBitsDrawn(const scene::SurfaceMaterial& surface, bool mapsOn,
                          lighting::Term term = lighting::Term::All);

// Whether the program of `bits` in `shading` reads uvs (SURFACE_UVS): for its texture or a map.
bool needsSurfaceUvs(std::uint8_t bits, lighting::Shading shading, bool textured);

// The #defines of `bits` for `model` in `shading` (ShaderComposer): NORMAL_MAP, ...,
// LIGHTING_MAPS, SURFACE_UVS, EMISSIVE, and the model's SPECULAR_MAP_F0 and
// APPLY_ROUGHNESS_MAP (lighting/Maps.h).
std::string mapDefines(std::uint8_t bits, lighting::ModelId model, lighting::Shading shading,
                       bool textured);

// The texture units of the maps; 0 is the colour texture's, 5 the shadow maps'.
namespace mapUnit {
inline constexpr GLuint normal = 1;
inline constexpr GLuint specular = 2;
inline constexpr GLuint roughness = 3;
inline constexpr GLuint occlusion = 4;
inline constexpr GLuint emissive = 6;
} // namespace mapUnit

class LightingProgram;
class TextureCache;

// Binds the object's maps of `bits` (those its program compiled in, mapBitsDrawn), and the uv
// scale where only maps (no colour texture) need uvs.
void bindSurfaceMaps(LightingProgram& program, TextureCache& textures,
                     const scene::SurfaceMaterial& surface, std::uint8_t bits);

} // namespace shadelab::render
