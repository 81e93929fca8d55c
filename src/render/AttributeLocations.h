// SPDX-License-Identifier: MIT
#pragma once
// The one place that numbers the vertex attributes. The composer passes these to GLSL as
// #defines (ATTRIB_POSITION, ...), so the shaders can never disagree with the buffers.

#include "gl/Api.h"

namespace shadelab::render::attribute {
inline constexpr GLuint position = 0;
inline constexpr GLuint normal = 1;
inline constexpr GLuint tangent = 2;
inline constexpr GLuint uv = 3;
// Instanced draws only (render/InstanceBuffer.h): per instance, not per vertex. A mat4 takes
// four locations (4 to 7), a mat3 three (8 to 10).
inline constexpr GLuint instanceModel = 4;
inline constexpr GLuint instanceNormalMatrix = 8;
// Flat shading without a geometry stage only (render/FacedMesh.h): the face's centroid.
inline constexpr GLuint faceCentre = 11;
} // namespace shadelab::render::attribute
