# SPDX-License-Identifier: MIT
# The shadelab command line: the only code that knows every layer.
find_package(benchmark REQUIRED)
add_executable(shadelab
    main.cpp VersionCommand.cpp Completion.cpp MemoryPolicy.cpp RenderCommand.cpp AnimateCommand.cpp AnimateFrames.cpp FrameFolder.cpp
    Ffmpeg.cpp Interrupt.cpp Progress.cpp ScenesCommand.cpp ModelsCommand.cpp BenchCommand.cpp BenchSupport.cpp
    SceneBench.cpp SceneBenchJson.cpp JsonText.cpp PickCommand.cpp RawGlFrame.cpp
    GradeCommand.cpp GradeBatch.cpp GradeValues.cpp ExerciseCommand.cpp)
set_target_properties(shadelab PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# app/Version.h: the version of project(VERSION), git's description of the commit and the linked
# libraries' licences (cmake/Version.cmake), rewritten at every build only when it changes.
set(SHADELAB_VERSION_HEADER ${PROJECT_BINARY_DIR}/generated/app/Version.h)
add_custom_target(shadelab_version
    COMMAND ${CMAKE_COMMAND} -DVERSION=${PROJECT_VERSION} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
            -DOUT=${SHADELAB_VERSION_HEADER} -P ${PROJECT_SOURCE_DIR}/cmake/Version.cmake
    BYPRODUCTS ${SHADELAB_VERSION_HEADER}
    COMMENT "shadelab version")
add_dependencies(shadelab shadelab_version)
target_include_directories(shadelab PRIVATE ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(shadelab PRIVATE
    shadelab_cli shadelab_viewer shadelab_figures shadelab_grade
    shadelab_render shadelab_platform shadelab_scene shadelab_lighting shadelab_io
    shadelab_reference nlohmann_json::nlohmann_json benchmark::benchmark shadelab_warnings)
