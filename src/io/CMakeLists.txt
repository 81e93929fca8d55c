# Images in memory, and PNG files written atomically. No GL.
# The browser build has no libpng (emscripten's ports cannot be fetched offline), so it
# encodes with stb's writer (PngEncodeStb.cpp); the page itself saves PNGs from the canvas.
if(EMSCRIPTEN)
    add_library(shadelab_io STATIC PngFile.cpp PngEncodeStb.cpp Image.cpp ImageDecode.cpp AtomicFile.cpp)
    target_link_libraries(shadelab_io PRIVATE shadelab_warnings PkgConfig::STB)
else()
    find_package(PNG REQUIRED)
    add_library(shadelab_io STATIC PngFile.cpp PngEncode.cpp Image.cpp ImageDecode.cpp AtomicFile.cpp)
    target_link_libraries(shadelab_io PRIVATE shadelab_warnings PkgConfig::STB PNG::PNG)
endif()
target_include_directories(shadelab_io PUBLIC ${PROJECT_SOURCE_DIR}/src)
