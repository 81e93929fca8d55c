#include "io/ImageDecode.h"

#include <string_view>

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

// stb_image sizes its buffer for a PNG's compressed data from each chunk's declared length
// before it checks that the bytes are there, so a 100-byte file that declares a 2 GB chunk
// asks for 2 GB (found by the image fuzzer). Every chunk must fit in the file; then no
// allocation can exceed the file's own size, which the loader caps.
void checkPngChunks(std::span<const std::uint8_t> bytes) {
    std::size_t at = 8; // after the signature
    while (at + 8 <= bytes.size()) {
        const std::uint32_t length = (std::uint32_t{bytes[at]} << 24) |
                                     (std::uint32_t{bytes[at + 1]} << 16) |
                                     (std::uint32_t{bytes[at + 2]} << 8) | bytes[at + 3];
        const bool isEnd = bytes[at + 4] == 'I' && bytes[at + 5] == 'E' && bytes[at + 6] == 'N' &&
                           bytes[at + 7] == 'D';
        // Length, type, data and CRC.
        if (length > bytes.size() - at - 8 || bytes.size() - at - 8 - length < 4) {
            if (isEnd && length == 0) {
                return; // an IEND without its CRC: stb_image stops before the CRC anyway
            }
            throw IoError("corrupt PNG data (a chunk runs past the end of the file)");
        }
        if (isEnd) {
            return;
        }
        at += 12 + static_cast<std::size_t>(length);
    }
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
    if (std::string_view(format) == "PNG") {
        checkPngChunks(bytes);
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
