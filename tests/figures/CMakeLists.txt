# SPDX-License-Identifier: MIT
# Figure tests. figures_tests: layout, text, SVG and raster back ends and plot contents (no GL),
# the compare grid and the pitfalls through headless EGL, and the commands run as a user would
# run them, as subprocesses of the built binary.
add_executable(figures_tests
    XmlCheck.cpp DrawingTest.cpp FiguresGlTest.cpp SlideFiguresGlTest.cpp FiguresCliTest.cpp)
target_compile_definitions(figures_tests PRIVATE SHADELAB_BINARY="$<TARGET_FILE:shadelab>")
target_link_libraries(figures_tests PRIVATE
    shadelab_figures shadelab_render shadelab_platform shadelab_scene shadelab_lighting
    shadelab_io shadelab_cli GTest::gtest GTest::gtest_main shadelab_warnings)
# The command-line tests run the binary, so it must be built first.
add_dependencies(figures_tests shadelab)
gtest_discover_tests(figures_tests DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "${SHADELAB_GL_TEST_ENVIRONMENT}" LABELS "figures;gl")
