# The repository's generated data matches its generator.
add_executable(tools_tests GeneratedTexturesTest.cpp)
target_link_libraries(tools_tests PRIVATE shadelab_texture_generator shadelab_io GTest::gtest_main
                                          shadelab_warnings)
target_compile_definitions(tools_tests PRIVATE SHADELAB_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
gtest_discover_tests(tools_tests)
