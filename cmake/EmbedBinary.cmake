# SPDX-License-Identifier: MIT
# Writes each file of INPUTS (paths under BASE) into OUTPUT as a byte array and an entry
# {"relative/path", bytes, size} of the table `embeddedAssets[]`, so images can be compiled
# into the binary next to the built-in scenes that use them. LAZY (paths under BASE too) are
# named in `lazyAssets[]` only: built-in files this build leaves out and fetches when a scene
# first needs them (the page's large images, docs/web.md).
string(REPLACE "|" ";" INPUTS "${INPUTS}")
string(REPLACE "|" ";" LAZY "${LAZY}")
set(arrays "")
set(table "")
set(index 0)
foreach(input IN LISTS INPUTS)
    file(RELATIVE_PATH name "${BASE}" "${input}")
    file(READ "${input}" hex HEX)
    string(LENGTH "${hex}" hexLength)
    math(EXPR size "${hexLength} / 2")
    string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1," bytes "${hex}")
    string(APPEND arrays "const unsigned char embeddedAsset${index}[] = {${bytes}};\n")
    string(APPEND table "    {\"${name}\", embeddedAsset${index}, ${size}},\n")
    math(EXPR index "${index} + 1")
endforeach()
if(index EQUAL 0)
    # An empty array is not C++; keep one harmless entry that no scene names.
    string(APPEND arrays "const unsigned char embeddedAsset0[] = {0};\n")
    string(APPEND table "    {\"\", embeddedAsset0, 0},\n")
endif()
# An empty name ends the list, so it is never an empty array.
set(lazyTable "")
foreach(input IN LISTS LAZY)
    file(RELATIVE_PATH name "${BASE}" "${input}")
    string(APPEND lazyTable "    \"${name}\",\n")
endforeach()
file(WRITE "${OUTPUT}.tmp" "${arrays}const EmbeddedAsset embeddedAssets[] = {\n${table}};\n"
     "const char* const lazyAssets[] = {\n${lazyTable}    \"\"};\n")
file(COPY_FILE "${OUTPUT}.tmp" "${OUTPUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUTPUT}.tmp")
