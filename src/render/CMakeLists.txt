# SPDX-License-Identifier: MIT
# The Renderer and what it draws with: programs per model x shading, GPU meshes, targets.
file(GLOB SHADELAB_SHADER_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders/*.glsl
     ${PROJECT_SOURCE_DIR}/shaders/*.vert ${PROJECT_SOURCE_DIR}/shaders/*.geom
     ${PROJECT_SOURCE_DIR}/shaders/*.frag)

add_library(shadelab_render STATIC
    ShaderSources.cpp ShaderComposer.cpp LightingProgram.cpp ProgramLibrary.cpp GpuMesh.cpp
    RenderTarget.cpp Renderer.cpp MeshCache.cpp TextureCache.cpp SurfaceMaps.cpp SkyPass.cpp PickPass.cpp
    UniformBlocks.cpp SharedUniforms.cpp ViewFrustum.cpp Lod.cpp LodMeshes.cpp ClosedMeshes.cpp
    DrawList.cpp InstanceBuffer.cpp MaterialBlock.cpp MaterialBuffers.cpp ShadowFitting.cpp ShadowBlock.cpp ShadowPass.cpp
    FacedMesh.cpp Transparency.cpp EnvironmentMaps.cpp ModelFileProgram.cpp ModelFileInline.cpp Pass.cpp StageInterface.cpp
    ShadowLayout.cpp)
shadelab_embed(TARGET shadelab_render OUTPUT EmbeddedShaders.inc
               COMMENT "Embedding the GLSL sources" FILES ${SHADELAB_SHADER_FILES})
# The viewer's wireframe outline needs glPolygonMode, which WebGL2 lacks: desktop only
# (docs/web.md).
if(NOT EMSCRIPTEN)
    target_sources(shadelab_render PRIVATE OverlayPass.cpp)
endif()
target_include_directories(shadelab_render PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(shadelab_render
    PUBLIC shadelab_gl shadelab_scene shadelab_lighting shadelab_io
    PRIVATE shadelab_warnings)
