# Images in memory, and PNG files written atomically. No GL.
find_package(PNG REQUIRED)
add_library(shadelab_io STATIC PngFile.cpp PngEncode.cpp Image.cpp ImageDecode.cpp AtomicFile.cpp)
target_include_directories(shadelab_io PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(shadelab_io PRIVATE shadelab_warnings PkgConfig::STB PNG::PNG)
