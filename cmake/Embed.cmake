# SPDX-License-Identifier: MIT
# Writes each file of INPUTS into OUTPUT as an entry {"stem", R"(contents)"} of a C++
# initializer list, so text files (scenes, GLSL) can be compiled into the binary.
# A raw-string delimiter that no file contains keeps the contents verbatim.
string(REPLACE "|" ";" INPUTS "${INPUTS}")
set(content "")
foreach(input IN LISTS INPUTS)
    get_filename_component(stem "${input}" NAME_WE)
    get_filename_component(name "${input}" NAME)
    file(READ "${input}" text)
    string(APPEND content "{\"${name}\", R\"shadelab_embed(${text})shadelab_embed\"},\n")
endforeach()
file(WRITE "${OUTPUT}.tmp" "${content}")
file(COPY_FILE "${OUTPUT}.tmp" "${OUTPUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUTPUT}.tmp")
