# SPDX-License-Identifier: MIT
# The command line as a user meets it: the built binary run as a subprocess.
add_executable(cli_tests RunShadelab.cpp RenderErrorsTest.cpp RenderCliTest.cpp PickCliTest.cpp
    MessageRulesCliTest.cpp AnimateCliTest.cpp AnimateErrorsTest.cpp GifFrames.cpp
    GradeCliTest.cpp ModelFileWarningCliTest.cpp ModelAloneCliTest.cpp DocsMatchCliTest.cpp
    TermCliTest.cpp)
# giflib's decoder reads animate's GIFs back, as a viewer would.
target_link_libraries(cli_tests PRIVATE shadelab_io GTest::gtest_main shadelab_warnings
    PkgConfig::GIF)
target_compile_definitions(cli_tests PRIVATE SHADELAB_BINARY="$<TARGET_FILE:shadelab>"
    SHADELAB_GRADE_DATA="${PROJECT_SOURCE_DIR}/tests/data/grade"
    SHADELAB_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data"
    SHADELAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(cli_tests shadelab)
gtest_discover_tests(cli_tests PROPERTIES ENVIRONMENT "${SHADELAB_GL_TEST_ENVIRONMENT}" LABELS cli)

# Every built-in scene, compare grid, sweep and pitfall against the images in tests/goldens/.
add_executable(golden_tests RunShadelab.cpp GoldenPicturesTest.cpp)
target_link_libraries(golden_tests PRIVATE shadelab_io shadelab_scene GTest::gtest_main
                                           shadelab_warnings)
target_compile_definitions(golden_tests PRIVATE SHADELAB_BINARY="$<TARGET_FILE:shadelab>"
                                                SHADELAB_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/goldens")
add_dependencies(golden_tests shadelab)
gtest_discover_tests(golden_tests PROPERTIES ENVIRONMENT "${SHADELAB_GL_TEST_ENVIRONMENT}" LABELS cli)
