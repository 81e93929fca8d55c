// SPDX-License-Identifier: MIT
#pragma once
// Where the GL declarations come from: libepoxy on the desktop (GL 3.3 / 4.5 core), and
// emscripten's OpenGL ES 3.0 headers in the browser, which it maps onto WebGL2. The only
// place that knows there are two; what differs at run time is asked of gl/Capabilities.h.

#if defined(__EMSCRIPTEN__)
#include <GLES3/gl3.h>
// Names of what WebGL2 lacks, so shared code can still spell them; gl::capabilities() keeps
// them from ever reaching the driver there.
#ifndef GL_GEOMETRY_SHADER
#define GL_GEOMETRY_SHADER 0x8DD9
#endif
#else
#include <epoxy/gl.h>
#endif
