# SPDX-License-Identifier: MIT
# The browser build (make web): the shared engine compiled by Debian's emscripten for WebGL2.
# Included from the top-level CMakeLists.txt when emcmake configures, in place of the
# pkg-config look-ups: emscripten has no pkg-config of its own, and em++ must not search
# /usr/include (glibc's headers there break it), so the header-only libraries it shares with
# the desktop come from a folder of symbolic links to exactly them.

set(SHADELAB_WEB_INCLUDE ${PROJECT_BINARY_DIR}/web-include)
file(MAKE_DIRECTORY ${SHADELAB_WEB_INCLUDE})
foreach(entry glm nlohmann stb tiny_obj_loader.h tiny_gltf.h)
    if(NOT EXISTS /usr/include/${entry})
        message(FATAL_ERROR "/usr/include/${entry} is missing: run scripts/deps.sh web")
    endif()
    file(CREATE_LINK /usr/include/${entry} ${SHADELAB_WEB_INCLUDE}/${entry} SYMBOLIC)
endforeach()

# The same target names the desktop's find_package and pkg_check_modules give, so the
# layers' own CMakeLists.txt files serve both builds.
add_library(glm::glm INTERFACE IMPORTED)
target_include_directories(glm::glm SYSTEM INTERFACE ${SHADELAB_WEB_INCLUDE})
add_library(nlohmann_json::nlohmann_json INTERFACE IMPORTED)
target_include_directories(nlohmann_json::nlohmann_json SYSTEM INTERFACE ${SHADELAB_WEB_INCLUDE})
add_library(PkgConfig::STB INTERFACE IMPORTED)
target_include_directories(PkgConfig::STB SYSTEM INTERFACE ${SHADELAB_WEB_INCLUDE}/stb)
# WebGL2 comes from the link flags of the page (src/web/CMakeLists.txt), not from a library.
add_library(PkgConfig::EPOXY INTERFACE IMPORTED)
# tinyobjloader is a compiled library on Debian; here its one header is compiled once.
add_library(shadelab_tinyobjloader STATIC ${PROJECT_SOURCE_DIR}/src/web/TinyObjLoader.cpp)
target_include_directories(shadelab_tinyobjloader SYSTEM PUBLIC ${SHADELAB_WEB_INCLUDE})
add_library(tinyobjloader::tinyobjloader ALIAS shadelab_tinyobjloader)
# tinygltf likewise, without stb (shadelab decodes a model's images with its own decoders).
add_library(shadelab_tinygltf STATIC ${PROJECT_SOURCE_DIR}/src/geometry/TinyGltfImplementation.cpp)
target_include_directories(shadelab_tinygltf SYSTEM PUBLIC ${SHADELAB_WEB_INCLUDE})
target_compile_definitions(shadelab_tinygltf PUBLIC TINYGLTF_NO_STB_IMAGE TINYGLTF_NO_STB_IMAGE_WRITE)
add_library(TinyGLTF::TinyGLTF ALIAS shadelab_tinygltf)

# The scene loader reports errors by exception: without -fexceptions emscripten aborts
# instead of catching them.
add_compile_options(-fexceptions)
add_link_options(-fexceptions)

add_subdirectory(src)
