# SPDX-License-Identifier: MIT
# Precompiled headers for the heaviest third-party headers, where many files of one target
# include them: nlohmann-json and GLM in the scene library (every loader file reaches json
# through Validator.h). A fresh build then parses them once instead of once per file: a loader
# file took 4.0 s of CPU instead of 6.3 s (docs/performance.md, "Building"). GoogleTest was
# measured too and left out: a test file took 7.9 s against 8.3 s, less than the header's own
# precompilation per test program costs.
#
# Off when a compiler launcher such as ccache is set: ccache does not cache a build that uses
# a precompiled header unless its sloppiness settings are relaxed, so the cache that the
# everyday builds share would miss every file. Off by default: a fresh build without ccache
# with -DSHADELAB_PCH=ON was tried and fails on Debian 12's GCC 12, which then reports a false
# -Wstringop-overflow inside <string> (char_traits.h) in BuiltinScenes.cpp and SceneWriter.cpp,
# an error under -Werror. Turn it on only with a compiler that builds it.
option(SHADELAB_PCH "Precompile nlohmann-json and GLM (builds without ccache)" OFF)

function(shadelab_precompile target)
    if(SHADELAB_PCH AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
        target_precompile_headers(${target} PRIVATE ${ARGN})
    endif()
endfunction()
