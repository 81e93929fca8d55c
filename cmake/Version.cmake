# SPDX-License-Identifier: MIT
# Writes OUT, the header of the version that `shadelab --version` prints, run as a script at
# every build (cmake -P) so the git description is never stale:
#   cmake -DVERSION=1.0.0 -DSOURCE_DIR=... -DOUT=.../Version.h -P cmake/Version.cmake
# The version itself has one place, the top-level CMakeLists.txt's project(VERSION); in a git
# work tree `git describe` adds which commit built it (and "-dirty" for uncommitted changes).
# The licences of the linked libraries come from THIRD-PARTY.md's table, also one place.
set(describe "")
find_package(Git QUIET)
if(GIT_FOUND AND EXISTS ${SOURCE_DIR}/.git)
    execute_process(COMMAND ${GIT_EXECUTABLE} describe --tags --always --dirty
                    WORKING_DIRECTORY ${SOURCE_DIR} OUTPUT_VARIABLE describe
                    OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE failed)
    if(failed)
        set(describe "")
    endif()
endif()
set(full ${VERSION})
if(describe)
    set(full "${VERSION} (git ${describe})")
endif()

# "name: licence" for each row of the table of linked libraries.
file(STRINGS ${SOURCE_DIR}/THIRD-PARTY.md lines)
set(inside OFF)
set(licences "")
foreach(line IN LISTS lines)
    if(line MATCHES "^## Linked into")
        set(inside ON)
    elseif(line MATCHES "^## ")
        set(inside OFF)
    elseif(inside AND line MATCHES "^\\| ([^|]+) \\| `[^|]+` \\| ([^|]+) \\|")
        string(APPEND licences "    \"${CMAKE_MATCH_1}: ${CMAKE_MATCH_2}\",\n")
    endif()
endforeach()

set(text "// Written by cmake/Version.cmake at build time; do not edit.
#pragma once
namespace shadelab::app {
inline constexpr const char* versionNumber = \"${VERSION}\";
inline constexpr const char* versionText = \"${full}\";
inline constexpr const char* linkedLicences[] = {
${licences}};
} // namespace shadelab::app
")
set(old "")
if(EXISTS ${OUT})
    file(READ ${OUT} old)
endif()
if(NOT old STREQUAL text)
    file(WRITE ${OUT} "${text}")
endif()
