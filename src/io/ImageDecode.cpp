#include "io/ImageDecode.h"

#include <stb_image.h>

#include "io/PngFile.h"

namespace shadelab::io {
namespace {

// stb_image reads many formats; the scene format promises PNG and JPEG, so only those pass.
const char* formatOf(std::span<const std::uint8_t> bytes) {
    if (bytes.size() >= 8 && bytes[0] == 0x89 && bytes[1] == 'P' && bytes[2] == 'N' &&
        bytes[3] == 'G') {
        return "PNG";
    }
    if (bytes.size() >= 3 && bytes[0] == 0xFF && bytes[1] == 0xD8 && bytes[2] == 0xFF) {
        return "JPEG";
    }
    return nullptr;
}

int byteCount(std::span<const std::uint8_t> bytes) {
    if (bytes.size() > static_cast<std::size_t>(INT32_MAX)) {
        throw IoError("the image file is larger than 2 GiB");
    }
    return static_cast<int>(bytes.size());
}

} // namespace

ImageInfo imageInfo(std::span<const std::uint8_t> bytes) {
    const char* format = formatOf(bytes);
    if (format == nullptr) {
        throw IoError("not a PNG or JPEG file");
    }
    ImageInfo info;
    int channels = 0;
    if (stbi_info_from_memory(bytes.data(), byteCount(bytes), &info.width, &info.height,
                              &channels) == 0) {
        throw IoError(std::string("corrupt ") + format + " header (" + stbi_failure_reason() + ")");
    }
    return info;
}

Image decodeImage(std::span<const std::uint8_t> bytes) {
    const char* format = formatOf(bytes);
    if (format == nullptr) {
        throw IoError("not a PNG or JPEG file");
    }
    int width = 0, height = 0, channels = 0;
    unsigned char* pixels =
        stbi_load_from_memory(bytes.data(), byteCount(bytes), &width, &height, &channels, 4);
    if (pixels == nullptr) {
        throw IoError(std::string("corrupt ") + format + " data (" + stbi_failure_reason() + ")");
    }
    std::vector<std::uint8_t> rgba(pixels, pixels + static_cast<std::size_t>(width) *
                                                        static_cast<std::size_t>(height) * 4);
    stbi_image_free(pixels);
    return Image(width, height, std::move(rgba));
}

} // namespace shadelab::io
