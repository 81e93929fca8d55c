# The shadelab command line: the only code that knows every layer.
find_package(benchmark REQUIRED)
# Argument parsing and scene options, shared by every command (viewer/ and figures/ too).
add_library(shadelab_cli STATIC Arguments.cpp SceneOptions.cpp)
target_include_directories(shadelab_cli PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(shadelab_cli PUBLIC shadelab_scene shadelab_lighting PRIVATE shadelab_warnings)

add_executable(shadelab
    main.cpp RenderCommand.cpp ScenesCommand.cpp ModelsCommand.cpp BenchCommand.cpp BenchSupport.cpp
    SceneBench.cpp RawGlFrame.cpp)
set_target_properties(shadelab PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(shadelab PRIVATE
    shadelab_cli shadelab_viewer shadelab_figures
    shadelab_render shadelab_platform shadelab_scene shadelab_lighting shadelab_io
    benchmark::benchmark shadelab_warnings)
