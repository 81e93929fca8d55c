# SPDX-License-Identifier: MIT
# Where GL contexts come from: HeadlessContext (EGL) and Window (GLFW) on the desktop,
# WebContext (WebGL2 through emscripten's GLFW) in the browser.
if(EMSCRIPTEN)
    add_library(shadelab_platform STATIC WebContext.cpp)
    target_include_directories(shadelab_platform PUBLIC ${PROJECT_SOURCE_DIR}/src)
    target_link_libraries(shadelab_platform PRIVATE shadelab_warnings)
    return()
endif()
add_library(shadelab_platform STATIC HeadlessContext.cpp DebugOutput.cpp Window.cpp)
target_include_directories(shadelab_platform PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(shadelab_platform PUBLIC PkgConfig::EPOXY PRIVATE PkgConfig::GLFW shadelab_warnings)
