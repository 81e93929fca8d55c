# The command line as a user meets it: the built binary run as a subprocess.
add_executable(cli_tests RunShadelab.cpp RenderErrorsTest.cpp RenderCliTest.cpp PickCliTest.cpp)
target_link_libraries(cli_tests PRIVATE shadelab_io GTest::gtest_main shadelab_warnings)
target_compile_definitions(cli_tests PRIVATE SHADELAB_BINARY="$<TARGET_FILE:shadelab>")
add_dependencies(cli_tests shadelab)
gtest_discover_tests(cli_tests PROPERTIES ENVIRONMENT "${SHADELAB_GL_TEST_ENVIRONMENT}" LABELS cli)
