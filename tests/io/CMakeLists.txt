# SPDX-License-Identifier: MIT
# The image decoders (libpng, libjpeg-turbo), on images written by their own encoders.
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)
find_package(ZLIB REQUIRED) # the proportional-decode test deflates its own PNG
add_executable(io_tests TestImages.cpp ImageDecodeTest.cpp GifPaletteTest.cpp ProportionalDecodeTest.cpp)
target_link_libraries(io_tests PRIVATE shadelab_io PNG::PNG JPEG::JPEG ZLIB::ZLIB GTest::gtest_main
                                       shadelab_warnings)
target_compile_definitions(io_tests PRIVATE
    SHADELAB_IMAGE_REGRESSIONS="${PROJECT_SOURCE_DIR}/tests/fuzz/regressions/image")
gtest_discover_tests(io_tests)
