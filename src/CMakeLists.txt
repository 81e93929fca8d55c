# SPDX-License-Identifier: MIT
# One target per layer. Each links only the layers below it, PRIVATE where it can; the
# `layering` test checks that includes keep to the same rules (docs/architecture.md).
add_subdirectory(geometry)
add_subdirectory(lighting)
add_subdirectory(scene)
add_subdirectory(reference)
add_subdirectory(io)

add_subdirectory(gl)
add_subdirectory(platform)
add_subdirectory(render)
add_subdirectory(grade)
# The browser build (cmake/Web.cmake) stops here: the page (web/) takes the place of the
# command line, the viewer and the figures.
if(EMSCRIPTEN)
    add_subdirectory(web)
    return()
endif()
add_subdirectory(cli)
add_subdirectory(viewer)
add_subdirectory(figures)
add_subdirectory(app)
