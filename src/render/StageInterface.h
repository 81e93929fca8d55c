// SPDX-License-Identifier: MIT
#pragma once
// The interface between the surface program's stages (surface.vert, flat.geom, surface.frag),
// declared once: a table of varyings (StageInterface.cpp), each with its type, array size,
// interpolation and the variants it exists in. The composer expands it into each stage's
// `out` and `in` declarations, so the stages cannot disagree on a name, a type, an array size
// or a qualifier (docs/architecture.md, "The stage interface").

#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include "gl/Api.h"
#include "lighting/Material.h"

namespace shadelab::render {

// What decides which varyings a program has.
struct InterfaceKey {
    lighting::Shading shading = lighting::Shading::Phong;
    bool geometryStage = false; // flat shading through flat.geom (stagesFor)
    bool textured = false;
    bool shadows = false;
    bool surfaceUvs = false; // SURFACE_UVS (render/SurfaceMaps.h, needsSurfaceUvs)
};

// Which of the two interfaces a varying crosses: into flat.geom (flat shading with a geometry
// stage only), or into the fragment stage, from flat.geom where there is one and from the
// vertex stage otherwise.
enum class Crossing : std::uint8_t { intoGeometry, intoFragment };

// A row's condition on a yes/no property of the variant.
enum class Need : std::uint8_t { any, yes, no };

namespace shadingBit {
inline constexpr std::uint8_t flat = 1;
inline constexpr std::uint8_t gouraud = 2;
inline constexpr std::uint8_t phong = 4;
} // namespace shadingBit

struct Varying {
    std::string_view name;
    std::string_view type;    // a GLSL type: vec2, vec3
    bool shadowParts = false; // an array of SHADOW_PARTS (shaders/shadows.glsl)
    bool flat = false;        // the `flat` qualifier: one value per face, not interpolated
    Crossing crossing = Crossing::intoFragment;
    std::uint8_t shadings = 0; // shadingBit
    Need textured = Need::any;
    Need shadows = Need::any;
    Need surfaceUvs = Need::any;
};

// Every row of the table.
std::span<const Varying> surfaceVaryings();

// Whether `varying` exists in the program of `key`.
bool present(const Varying& varying, const InterfaceKey& key);

// The `in` and `out` declarations of `stage` (GL_VERTEX_SHADER, GL_GEOMETRY_SHADER or
// GL_FRAGMENT_SHADER) in the program of `key`, one per line.
std::string stageInterfaceGlsl(GLenum stage, const InterfaceKey& key);

} // namespace shadelab::render
