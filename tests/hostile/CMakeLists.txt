# SPDX-License-Identifier: MIT
# Hostile input (issue 12): every case runs under bounded.sh with a memory and time bound of
# its own, so unbounded or quadratic behaviour fails the test run, whatever the assertions say.
set(SHADELAB_BOUNDED ${CMAKE_CURRENT_SOURCE_DIR}/bounded.sh)

# add_bounded_test(NAME TARGET FILTER MEMORY_MB SECONDS): one CTest case running the gtest cases
# FILTER of TARGET under the bounds. The sanitizer build bounds time only (bounded.sh), with
# five times as long.
function(add_bounded_test name target filter memory_mb seconds)
    if(SHADELAB_SANITIZE)
        set(memory_mb 0)
        math(EXPR seconds "${seconds} * 5")
    endif()
    add_test(NAME hostile.${name}
             COMMAND ${SHADELAB_BOUNDED} ${memory_mb} ${seconds} $<TARGET_FILE:${target}>
                     --gtest_filter=${filter})
    set_tests_properties(hostile.${name} PROPERTIES LABELS hostile)
endfunction()

add_executable(hostile_loader_tests HostileSupport.cpp LoaderHostileTest.cpp ObjHostileTest.cpp)
target_link_libraries(hostile_loader_tests PRIVATE shadelab_scene shadelab_geometry
                                                   GTest::gtest_main shadelab_warnings)
add_bounded_test(nesting hostile_loader_tests "Nesting.*" 512 20)
add_bounded_test(obj hostile_loader_tests "Obj.*" 512 20)
add_bounded_test(suggestions hostile_loader_tests "Suggestions.*" 256 10)
add_bounded_test(utf8 hostile_loader_tests "Utf8.*" 128 10)
add_bounded_test(budget hostile_loader_tests "Budget.*" 256 10)
add_bounded_test(wording hostile_loader_tests "Wording.*" 256 10)

add_executable(hostile_io_tests HostileSupport.cpp AtomicFileTest.cpp)
target_link_libraries(hostile_io_tests PRIVATE shadelab_io shadelab_scene GTest::gtest_main
                                               shadelab_warnings)
add_bounded_test(temporary_files hostile_io_tests "AtomicFile.*" 256 20)

add_executable(hostile_scene_tests HostileSupport.cpp SceneHostileTest.cpp)
target_link_libraries(hostile_scene_tests PRIVATE shadelab_scene GTest::gtest_main
                                                  shadelab_warnings)
add_bounded_test(names hostile_scene_tests "Names.*" 128 10)
add_bounded_test(finite hostile_scene_tests "Finite.*" 128 10)

# The command line as a user meets it: the binary in a sandbox (tests/cli/RunShadelab.cpp).
add_executable(hostile_cli_tests ${PROJECT_SOURCE_DIR}/tests/cli/RunShadelab.cpp CliHostileTest.cpp)
target_include_directories(hostile_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/cli)
target_link_libraries(hostile_cli_tests PRIVATE GTest::gtest_main shadelab_warnings)
target_compile_definitions(hostile_cli_tests PRIVATE SHADELAB_BINARY="$<TARGET_FILE:shadelab>")
add_dependencies(hostile_cli_tests shadelab)
add_bounded_test(cli hostile_cli_tests "*" 4096 120)
set_tests_properties(hostile.cli PROPERTIES ENVIRONMENT "${SHADELAB_GL_TEST_ENVIRONMENT}")
