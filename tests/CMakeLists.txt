# SPDX-License-Identifier: MIT
find_package(GTest REQUIRED)
include(GoogleTest)

# Tests that make a GL context run with leak detection off under the sanitizers: Mesa's
# driver allocates a few bytes it never frees and is dlclose()d by eglTerminate, so LeakSanitizer
# can neither symbolise nor suppress those reports. AddressSanitizer and UBSan stay fully on;
# the tests without GL (lighting, scene, geometry) keep leak detection too.
set(SHADELAB_GL_TEST_ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")

# Each folder holds the tests of one layer; the GL tests among them (which need a context)
# carry the label gl.
add_subdirectory(lighting)
add_subdirectory(scene)
add_subdirectory(geometry)
add_subdirectory(io)
add_subdirectory(render)
add_subdirectory(cli)
add_subdirectory(viewer)
add_subdirectory(figures)
add_subdirectory(tools)
add_subdirectory(hostile)
add_subdirectory(fuzz)
add_subdirectory(parameter-row)

# Includes must keep to the layers of docs/architecture.md.
add_test(NAME layering COMMAND ${PROJECT_SOURCE_DIR}/tests/layering/check-layering.sh
                               ${PROJECT_SOURCE_DIR}/src)

# The UML diagram of docs/architecture.md names only classes that exist.
add_test(NAME uml COMMAND ${PROJECT_SOURCE_DIR}/tests/docs/check-uml.sh
                          ${PROJECT_SOURCE_DIR}/docs/uml/core-classes.dot ${PROJECT_SOURCE_DIR}/src)

# Every source file names its licence (scripts/spdx.sh says which files and prints the fix).
add_test(NAME spdx COMMAND ${PROJECT_SOURCE_DIR}/scripts/spdx.sh ${PROJECT_SOURCE_DIR})

# What is released: the default build's binary, its install and its package. A sanitizer build
# links the sanitizers' runtimes and is never installed, so it checks none of these.
if(NOT SHADELAB_SANITIZE)
    # The libraries the binary links are those of THIRD-PARTY.md's table, none of them copyleft.
    add_test(NAME linked-libraries COMMAND ${PROJECT_SOURCE_DIR}/tests/licence/check-linked.sh
                                           $<TARGET_FILE:shadelab> ${PROJECT_SOURCE_DIR}/THIRD-PARTY.md)

    # `make install` into a staging folder, the staged binary run from an empty folder; `make deb`'s
    # package and its dependencies (dpkg-shlibdeps).
    add_test(NAME install-staged COMMAND ${PROJECT_SOURCE_DIR}/tests/install/check-install.sh
                                         ${PROJECT_BINARY_DIR})
    add_test(NAME deb-package COMMAND ${PROJECT_SOURCE_DIR}/tests/install/check-deb.sh
                                      ${PROJECT_BINARY_DIR})
    set_tests_properties(install-staged deb-package PROPERTIES RESOURCE_LOCK install LABELS install)
endif()
