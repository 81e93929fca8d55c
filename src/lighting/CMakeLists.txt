# SPDX-License-Identifier: MIT
# The formulas of LIGHTING.md in double precision, and the registry of lighting models.
# No GL: the scene loader, the CPU reference and the renderer all read the registry.
add_library(shadelab_lighting STATIC Registry.cpp Parameters.cpp Models.cpp Evaluate.cpp Maps.cpp
                                     Environment.cpp Terms.cpp
                                     ModelFile.cpp ModelFileShader.cpp ModelFileMaterial.cpp
                                     GlslNames.cpp)
target_include_directories(shadelab_lighting PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(shadelab_lighting PUBLIC glm::glm PRIVATE shadelab_warnings)
