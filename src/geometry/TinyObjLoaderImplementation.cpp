// SPDX-License-Identifier: MIT
// The fuzz build's own copy of tinyobjloader (SHADELAB_FUZZ=ON only; see CMakeLists.txt):
// Debian's header with its implementation, compiled with the fuzzers' instrumentation.
#define TINYOBJLOADER_IMPLEMENTATION
#include <tiny_obj_loader.h>
