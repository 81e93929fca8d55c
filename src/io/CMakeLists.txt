# Images in memory, and PNG files written atomically. No GL.
# Images are decoded by libpng and libjpeg-turbo (Decoders.h), never by stb_image.
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)
add_library(shadelab_io STATIC PngFile.cpp PngEncode.cpp Image.cpp ImageDecode.cpp PngDecode.cpp
    JpegDecode.cpp AtomicFile.cpp)
target_include_directories(shadelab_io PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(shadelab_io PRIVATE shadelab_warnings PNG::PNG JPEG::JPEG)
