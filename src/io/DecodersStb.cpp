// SPDX-License-Identifier: MIT
// The browser build's decoders (Decoders.h) through stb_image, whose implementation
// PngEncodeStb.cpp compiles: emscripten's libpng and libjpeg ports cannot be fetched offline.
// The page decodes only the images embedded in the build and those of the scenes it ships,
// never a file from the user's disk, so stb_image stays off the untrusted path there too
// (docs/web.md, docs/security.md). The desktop uses PngDecode.cpp and JpegDecode.cpp.

#include <climits>
#include <string>

#include <stb_image.h>

#include "io/Decoders.h"
#include "io/PngFile.h"

namespace shadelab::io {
namespace {

int byteCount(std::span<const std::uint8_t> bytes) {
    if (bytes.size() > static_cast<std::size_t>(INT_MAX)) {
        throw IoError("the image is larger than 2 GB");
    }
    return static_cast<int>(bytes.size());
}

ImageInfo info(std::span<const std::uint8_t> bytes, const char* format) {
    ImageInfo out;
    int channels = 0;
    if (stbi_info_from_memory(bytes.data(), byteCount(bytes), &out.width, &out.height, &channels) ==
        0) {
        throw IoError(std::string("corrupt ") + format + " header (" + stbi_failure_reason() + ")");
    }
    return out;
}

Image decode(std::span<const std::uint8_t> bytes, const char* format) {
    int width = 0, height = 0, channels = 0;
    stbi_uc* pixels =
        stbi_load_from_memory(bytes.data(), byteCount(bytes), &width, &height, &channels, 4);
    if (pixels == nullptr) {
        throw IoError(std::string("corrupt ") + format + " data (" + stbi_failure_reason() + ")");
    }
    std::vector<std::uint8_t> rgba(pixels, pixels + static_cast<std::size_t>(width) * height * 4);
    stbi_image_free(pixels);
    return Image(width, height, std::move(rgba));
}

} // namespace

ImageInfo pngInfo(std::span<const std::uint8_t> bytes) {
    return info(bytes, "PNG");
}
Image decodePng(std::span<const std::uint8_t> bytes) {
    return decode(bytes, "PNG");
}
ImageInfo jpegInfo(std::span<const std::uint8_t> bytes) {
    return info(bytes, "JPEG");
}
Image decodeJpeg(std::span<const std::uint8_t> bytes) {
    return decode(bytes, "JPEG");
}

} // namespace shadelab::io
