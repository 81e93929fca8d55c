# SPDX-License-Identifier: MIT
# The CPU reference renderer: the formulas of LIGHTING.md in double precision, over the same
# triangles the GPU draws, one ray per pixel centre. No GL at all.
add_library(shadelab_reference STATIC ReferenceRenderer.cpp ImageCompare.cpp TextureSampling.cpp
    ReferenceShading.cpp MapShading.cpp ShadowRays.cpp TriangleBvh.cpp Rasteriser.cpp BlendLayers.cpp
    EnvironmentIntegrals.cpp)
target_include_directories(shadelab_reference PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(shadelab_reference
    PUBLIC shadelab_scene shadelab_lighting shadelab_io
    PRIVATE shadelab_warnings)
