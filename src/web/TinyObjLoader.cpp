// SPDX-License-Identifier: MIT
// tinyobjloader's implementation, for the browser build only: Debian's desktop package
// ships it compiled, emscripten needs it as source (cmake/Web.cmake).
#define TINYOBJLOADER_IMPLEMENTATION
#include <tiny_obj_loader.h>
