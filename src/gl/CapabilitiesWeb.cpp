// SPDX-License-Identifier: MIT
// WebGL2 (OpenGL ES 3.0): no geometry stage, no depth readback, and GLSL ES
// 3.00, whose fragment stage has no default float precision; highp everywhere matches the
// desktop's 32-bit floats, which the pixel comparison with the native renders needs.

#include "gl/Capabilities.h"

namespace shadelab::gl {

Capabilities platformCapabilities() {
    Capabilities web;
    web.geometryShaders = false;
    web.depthReadback = false;
    web.anisotropicFiltering = false;
    web.separateShaderUnits = false;
    web.glslHeader = "#version 300 es\n"
                     "precision highp float;\n"
                     "precision highp int;\n"
                     "precision highp sampler2D;\n"
                     "precision highp samplerCube;\n"
                     "precision highp sampler2DArrayShadow;\n";
    return web;
}

} // namespace shadelab::gl
