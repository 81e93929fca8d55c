# The interactive viewer: a GLFW window, camera control, live switching, a Dear ImGui panel.
add_library(shadelab_viewer STATIC ViewCommand.cpp)
target_include_directories(shadelab_viewer PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(shadelab_viewer
    PUBLIC shadelab_cli
    PRIVATE shadelab_render shadelab_platform shadelab_io shadelab_warnings)
