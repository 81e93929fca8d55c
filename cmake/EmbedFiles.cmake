# SPDX-License-Identifier: MIT
# shadelab_embed(TARGET OUTPUT INC [BINARY BASE DIR] COMMENT TEXT FILES ...): compiles FILES
# into TARGET as the entries of INC, made again whenever one of them changes; the target
# includes INC from its own binary folder. Text files go through cmake/Embed.cmake as
# {"name", R"(contents)"}; with BINARY, through cmake/EmbedBinary.cmake as byte arrays named
# by their path below DIR. The built-in scenes, their images and models, the pitfalls' scenes
# and the GLSL sources are all embedded this one way. LAZY FILES... (with BINARY) are only
# named in INC: built-in files the build leaves out, for its user to fetch when first needed.
function(shadelab_embed)
    cmake_parse_arguments(EMBED "BINARY" "TARGET;OUTPUT;BASE;COMMENT" "FILES;LAZY" ${ARGN})
    set(output ${CMAKE_CURRENT_BINARY_DIR}/${EMBED_OUTPUT})
    set(script ${PROJECT_SOURCE_DIR}/cmake/Embed.cmake)
    set(extra "")
    if(EMBED_BINARY)
        set(script ${PROJECT_SOURCE_DIR}/cmake/EmbedBinary.cmake)
        string(REPLACE ";" "|" lazy "${EMBED_LAZY}")
        set(extra -DBASE=${EMBED_BASE} "-DLAZY=${lazy}")
    endif()
    # A CMake list would be split by the shell; pass it joined with "|".
    string(REPLACE ";" "|" joined "${EMBED_FILES}")
    add_custom_command(
        OUTPUT ${output}
        COMMAND ${CMAKE_COMMAND} -DOUTPUT=${output} "-DINPUTS=${joined}" ${extra} -P ${script}
        DEPENDS ${EMBED_FILES} ${script}
        COMMENT "${EMBED_COMMENT}" VERBATIM)
    target_sources(${EMBED_TARGET} PRIVATE ${output})
    target_include_directories(${EMBED_TARGET} PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
endfunction()
