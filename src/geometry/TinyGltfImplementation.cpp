// SPDX-License-Identifier: MIT
// tinygltf's implementation, compiled from Debian's header where the shared library will not
// do: the fuzz build (SHADELAB_FUZZ=ON), so libFuzzer's coverage and ASan see inside the
// parser, and the browser build, where emscripten needs it as source (cmake/Web.cmake).
// Without stb: shadelab decodes images with its own decoders (GltfModel.cpp keeps the bytes),
// and never writes glTF.
#define TINYGLTF_IMPLEMENTATION
#include <tiny_gltf.h>
