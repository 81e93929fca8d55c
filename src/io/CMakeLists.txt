# SPDX-License-Identifier: MIT
# Images in memory, and PNG and GIF files written atomically. No GL.
# Images are decoded by libpng and libjpeg-turbo (Decoders.h), never by stb_image. The browser
# build has neither (emscripten's ports cannot be fetched offline), so there stb's writer
# encodes (PngEncodeStb.cpp) and stb_image decodes the embedded images (DecodersStb.cpp).
if(EMSCRIPTEN)
    add_library(shadelab_io STATIC PngFile.cpp PngEncodeStb.cpp Image.cpp ImageDecode.cpp
        DecodersStb.cpp AtomicFile.cpp)
    target_link_libraries(shadelab_io PRIVATE shadelab_warnings PkgConfig::STB)
else()
    find_package(PNG REQUIRED)
    find_package(JPEG REQUIRED)
    # GIFs (GifFile.cpp, for `shadelab animate`) are desktop only: giflib writes them, the
    # palette and the dithering are our own (GifPalette.cpp, GifDither.cpp).
    add_library(shadelab_io STATIC PngFile.cpp PngEncode.cpp Image.cpp ImageDecode.cpp PngDecode.cpp
        JpegDecode.cpp AtomicFile.cpp GifFile.cpp GifPalette.cpp GifDither.cpp)
    target_link_libraries(shadelab_io PRIVATE shadelab_warnings PNG::PNG JPEG::JPEG PkgConfig::GIF)
endif()
target_include_directories(shadelab_io PUBLIC ${PROJECT_SOURCE_DIR}/src)
