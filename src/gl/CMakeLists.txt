# Move-only RAII wrappers over single GL objects. Knows nothing of scenes.
add_library(shadelab_gl STATIC Buffer.cpp VertexArray.cpp Shader.cpp Program.cpp Framebuffer.cpp IdFramebuffer.cpp Texture.cpp
                               Limits.cpp DepthLayers.cpp)
target_include_directories(shadelab_gl PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(shadelab_gl PUBLIC PkgConfig::EPOXY glm::glm PRIVATE shadelab_warnings)
