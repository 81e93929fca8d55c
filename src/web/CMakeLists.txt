# SPDX-License-Identifier: MIT
# The page's engine: the shared layers, the camera controller and the edit history of the
# viewer (so undo is the viewer's), and the few functions the page calls (WebApi.cpp). Linked
# into shadelab.js + shadelab.wasm beside the hand-written files of web/, copied next to them.
add_executable(shadelab_web
    WebApi.cpp WebSession.cpp Describe.cpp ParameterTable.cpp MovingFrame.cpp ModelScene.cpp
    WebModelApi.cpp ModelEditor.cpp WebSessionEdits.cpp EditJson.cpp
    ${PROJECT_SOURCE_DIR}/src/viewer/CameraController.cpp
    ${PROJECT_SOURCE_DIR}/src/viewer/EditHistory.cpp)
set_target_properties(shadelab_web PROPERTIES OUTPUT_NAME shadelab SUFFIX .js
                                              RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(shadelab_web PRIVATE
    shadelab_grade shadelab_render shadelab_platform shadelab_scene shadelab_lighting shadelab_io
    nlohmann_json::nlohmann_json glm::glm shadelab_warnings)
target_link_options(shadelab_web PRIVATE
    -sUSE_GLFW=3 -sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2 -sALLOW_MEMORY_GROWTH=1
    -sENVIRONMENT=web -sEXPORTED_RUNTIME_METHODS=ccall,cwrap,UTF8ToString,HEAPU8,FS -sFORCE_FILESYSTEM=1)
foreach(file index.html app.js page.js controls.js input.js files.js editor.js style.css)
    configure_file(${PROJECT_SOURCE_DIR}/web/${file} ${PROJECT_BINARY_DIR}/${file} COPYONLY)
endforeach()
# Each file of the page also gzipped beside it (FILE.gz), for a server that sends a file's
# precompressed copy to a browser that accepts it (docs/web.md, "Serving it"): the .wasm
# goes over the wire at about 60 % of its size. -n: no name or time inside, the same bytes
# every build.
find_program(SHADELAB_GZIP gzip REQUIRED)
set(SHADELAB_WEB_COMPRESSED "")
foreach(file index.html app.js page.js controls.js input.js files.js editor.js style.css shadelab.js
             shadelab.wasm)
    add_custom_command(OUTPUT ${PROJECT_BINARY_DIR}/${file}.gz
                       COMMAND ${SHADELAB_GZIP} -9 -n -k -f ${PROJECT_BINARY_DIR}/${file}
                       DEPENDS ${PROJECT_BINARY_DIR}/${file} shadelab_web VERBATIM)
    list(APPEND SHADELAB_WEB_COMPRESSED ${PROJECT_BINARY_DIR}/${file}.gz)
endforeach()
add_custom_target(shadelab_web_compressed ALL DEPENDS ${SHADELAB_WEB_COMPRESSED})
