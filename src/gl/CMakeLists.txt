# SPDX-License-Identifier: MIT
# Move-only RAII wrappers over single GL objects. Knows nothing of scenes.
# What the target's GL offers (gl/Capabilities.h) is decided by which file is compiled.
if(EMSCRIPTEN)
    set(SHADELAB_GL_CAPABILITIES CapabilitiesWeb.cpp)
else()
    set(SHADELAB_GL_CAPABILITIES CapabilitiesDesktop.cpp)
endif()
add_library(shadelab_gl STATIC Buffer.cpp VertexArray.cpp Shader.cpp Program.cpp Framebuffer.cpp IdFramebuffer.cpp Texture.cpp
                                Limits.cpp DepthLayers.cpp RenderState.cpp TextureFramebuffer.cpp Capabilities.cpp ${SHADELAB_GL_CAPABILITIES})
target_include_directories(shadelab_gl PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(shadelab_gl PUBLIC PkgConfig::EPOXY glm::glm PRIVATE shadelab_warnings)
