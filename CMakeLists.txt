# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.25)
# The one place of the version: `shadelab --version`, the man page and the package read it.
project(shadelab VERSION 1.0.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release)
endif()

option(SHADELAB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SHADELAB_TESTS "Build the tests" ON)
option(SHADELAB_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only; make fuzz)" OFF)

# Every target of ours gets the same strict warnings; third-party headers are
# included as SYSTEM so their warnings do not count against us.
add_library(shadelab_warnings INTERFACE)
target_compile_options(shadelab_warnings INTERFACE -Wall -Wextra -Wpedantic -Werror)
# GCC 12 reports false -Wrestrict errors inside libstdc++ for ordinary "literal" + std::string
# at -O2 (GCC bug 105329); the diagnostic is unusable there, so it alone is switched off.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(shadelab_warnings INTERFACE -Wno-restrict)
endif()
if(SHADELAB_SANITIZE)
    target_compile_options(shadelab_warnings INTERFACE -fsanitize=address,undefined
                                                       -fno-omit-frame-pointer -fno-sanitize-recover=all)
    target_link_options(shadelab_warnings INTERFACE -fsanitize=address,undefined)
endif()

# The fuzz build instruments every library for libFuzzer's coverage feedback, with ASan and
# UBSan, so a finding in any layer the input reaches is reported where it happens.
if(SHADELAB_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
        message(FATAL_ERROR "SHADELAB_FUZZ needs clang: CXX=clang++ CC=clang (make fuzz does it)")
    endif()
    target_compile_options(shadelab_warnings INTERFACE -fsanitize=fuzzer-no-link,address,undefined
                                                       -fno-omit-frame-pointer -fno-sanitize-recover=all -g)
    target_link_options(shadelab_warnings INTERFACE -fsanitize=address,undefined)
endif()

# shadelab_precompile(), which the libraries call on both targets.
include(cmake/Precompile.cmake)
include(cmake/EmbedFiles.cmake)

# `make web`: the same engine for the browser (cmake/Web.cmake); no tests, no command line.
if(EMSCRIPTEN)
    include(cmake/Web.cmake)
    return()
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
# `shadelab animate`'s GIFs: giflib writes them; the palette is our own (io/GifPalette.h).
pkg_check_modules(GIF REQUIRED IMPORTED_TARGET libgif)
find_package(glm REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(TinyGLTF REQUIRED) # glTF 2.0 models (geometry/GltfModel.h)

add_subdirectory(src)
add_subdirectory(tools)
include(cmake/Install.cmake)
if(SHADELAB_FUZZ)
    add_subdirectory(tests/fuzz)
elseif(SHADELAB_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()
