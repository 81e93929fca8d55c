// SPDX-License-Identifier: MIT
#pragma once
// What the current GL offers beyond what the desktop's 3.3 core and WebGL2 share. The renderer
// asks here and takes a path both can run, instead of spreading #ifdefs through render/.
// docs/web.md lists what each flag changes.

#include <string_view>

namespace shadelab::gl {

struct Capabilities {
    // Flat shading's face colour comes from flat.geom; without it, from per-face vertices.
    bool geometryShaders = true;
    // glReadPixels of GL_DEPTH_COMPONENT (the world point of a pick); absent from WebGL2.
    bool depthReadback = true;
    // GL_TEXTURE_MAX_ANISOTROPY where the driver has it; WebGL2 only through an extension
    // that the page does not enable, so there "anisotropic" is trilinear.
    bool anisotropicFiltering = true;
    // Several shader objects of one stage in one program: a model file's unit beside the
    // stage (render/ModelFileProgram.h). GLSL ES 3.00 links one per stage, so on the page the
    // unit is composed into the stage's own source instead (render/ModelFileInline.h).
    bool separateShaderUnits = true;
    // "#version 330 core", or "#version 300 es" with precision qualifiers.
    std::string_view glslHeader = "#version 330 core\n";
};

// What this build's GL offers (desktop or web); the same for every context of the process.
const Capabilities& capabilities();

// For tests on the desktop: run the paths the browser takes (for example flat shading
// without a geometry shader) and compare them with the reference. Programs already built
// keep their old GLSL, so use a new Renderer after a change.
void overrideCapabilities(const Capabilities& capabilities);
void restoreCapabilities();

// The target's own answer (CapabilitiesDesktop.cpp or CapabilitiesWeb.cpp, chosen by CMake).
Capabilities platformCapabilities();

} // namespace shadelab::gl
