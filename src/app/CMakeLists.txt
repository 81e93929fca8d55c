# The shadelab command line: the only code that knows every layer.
find_package(benchmark REQUIRED)
add_executable(shadelab
    main.cpp MemoryPolicy.cpp RenderCommand.cpp AnimateCommand.cpp AnimateFrames.cpp FrameFolder.cpp
    Ffmpeg.cpp Interrupt.cpp Progress.cpp ScenesCommand.cpp ModelsCommand.cpp BenchCommand.cpp BenchSupport.cpp
    SceneBench.cpp SceneBenchJson.cpp JsonText.cpp PickCommand.cpp RawGlFrame.cpp)
set_target_properties(shadelab PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_compile_definitions(shadelab PRIVATE SHADELAB_VERSION="${PROJECT_VERSION}")
target_link_libraries(shadelab PRIVATE
    shadelab_cli shadelab_viewer shadelab_figures
    shadelab_render shadelab_platform shadelab_scene shadelab_lighting shadelab_io
    benchmark::benchmark shadelab_warnings)
