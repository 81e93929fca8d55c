# Teaching figures: comparison grids, shininess and lobe plots, the lecture's pitfalls.
add_library(shadelab_figures STATIC FigureCommands.cpp)
target_include_directories(shadelab_figures PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(shadelab_figures
    PUBLIC shadelab_cli
    PRIVATE shadelab_render shadelab_platform shadelab_io shadelab_warnings)
