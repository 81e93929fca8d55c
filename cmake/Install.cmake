# SPDX-License-Identifier: MIT
# `make install PREFIX=...` and `make deb` (docs/install.md): the binary, its docs, a man page
# made from `shadelab --help` by help2man, and a bash completion that the binary writes from
# its own command table. Shaders, built-in scenes and their images are compiled into the
# binary, so nothing else is needed at run time.
include(GNUInstallDirs)
# `make install` and CPack install what is built: without this their preinstall step builds the
# whole tree, tests included. The Makefile's install and deb targets build the binary, its man
# page and its completion (shadelab_install_files) first.
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY ON)

set(SHADELAB_MAN_PAGE ${PROJECT_BINARY_DIR}/shadelab.1)
set(SHADELAB_COMPLETION ${PROJECT_BINARY_DIR}/shadelab.bash-completion)
find_program(HELP2MAN help2man)
if(HELP2MAN)
    # --version-string: help2man would otherwise run --version, which opens a GL context.
    add_custom_command(OUTPUT ${SHADELAB_MAN_PAGE}
        COMMAND ${HELP2MAN} --no-info --no-discard-stderr --version-string=${PROJECT_VERSION}
                --name "classic lighting and shading models, rendered and checked"
                --include ${PROJECT_SOURCE_DIR}/docs/man-extra.h2m
                --output ${SHADELAB_MAN_PAGE} $<TARGET_FILE:shadelab>
        DEPENDS shadelab ${PROJECT_SOURCE_DIR}/docs/man-extra.h2m
        COMMENT "man page from shadelab --help (help2man)")
    set(man_output ${SHADELAB_MAN_PAGE})
else()
    message(WARNING "help2man is missing (scripts/deps.sh installs it): no man page is installed")
    set(man_output "")
endif()
add_custom_command(OUTPUT ${SHADELAB_COMPLETION}
    COMMAND $<TARGET_FILE:shadelab> completion bash > ${SHADELAB_COMPLETION}
    DEPENDS shadelab
    COMMENT "bash completion from shadelab's command table")
add_custom_target(shadelab_install_files ALL DEPENDS ${man_output} ${SHADELAB_COMPLETION})

install(TARGETS shadelab RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES README.md LICENSE THIRD-PARTY.md CHANGELOG.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs
        PATTERN "man-extra.h2m" EXCLUDE PATTERN "uml" EXCLUDE)
if(HELP2MAN)
    install(FILES ${SHADELAB_MAN_PAGE} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
endif()
install(FILES ${SHADELAB_COMPLETION} DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
        RENAME shadelab)

# `make deb`: a Debian package whose Depends come from the libraries the binary links
# (dpkg-shlibdeps), plus what it loads rather than links: Mesa's EGL driver.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME shadelab)
set(CPACK_PACKAGE_VENDOR "the shadelab authors")
set(CPACK_PACKAGE_CONTACT "the shadelab authors <shadelab@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "classic lighting and shading models of a graphics course, rendered and checked")
set(CPACK_PACKAGE_DESCRIPTION
    "shadelab renders the lighting models of a computer-graphics course (Lambert, Phong,\
 Blinn-Phong, Cook-Torrance, Strauss, Ward...) headless to PNG, GIF or MP4, or in an\
 interactive viewer, and checks every picture against a CPU reference renderer.")
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libegl-mesa0, libgl1-mesa-dri")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "fonts-dejavu-core")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "ffmpeg, xvfb")
set(CPACK_PACKAGE_DIRECTORY ${PROJECT_BINARY_DIR}/package)
include(CPack)
