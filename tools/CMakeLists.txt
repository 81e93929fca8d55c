# SPDX-License-Identifier: MIT
# Tools that make the repository's own data: the built-in scenes' textures (`make textures`).
add_library(shadelab_texture_generator STATIC TextureGenerator.cpp)
target_include_directories(shadelab_texture_generator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shadelab_texture_generator PUBLIC shadelab_io glm::glm PRIVATE shadelab_warnings)

add_executable(make-textures make-textures.cpp)
target_link_libraries(make-textures PRIVATE shadelab_texture_generator shadelab_io shadelab_warnings)

# How much a GIF's palette bands a gradient (docs/animate.md measures with it).
add_executable(gif-banding gif-banding.cpp)
target_link_libraries(gif-banding PRIVATE shadelab_io PkgConfig::GIF shadelab_warnings)
