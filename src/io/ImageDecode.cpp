// SPDX-License-Identifier: MIT
// Texture images: the format from the file's first bytes, then the hardened decoder for it
// (Decoders.h). stb_image is not used on this path: scene textures, sky images and the images
// a model names are untrusted input.

#include "io/ImageDecode.h"

#include "io/Decoders.h"
#include "io/PngFile.h"

namespace shadelab::io {
namespace {

enum class Format { Png, Jpeg, Other };

// The scene format promises PNG and JPEG; only those pass.
Format formatOf(std::span<const std::uint8_t> bytes) {
    if (bytes.size() >= 8 && bytes[0] == 0x89 && bytes[1] == 'P' && bytes[2] == 'N' &&
        bytes[3] == 'G') {
        return Format::Png;
    }
    if (bytes.size() >= 3 && bytes[0] == 0xFF && bytes[1] == 0xD8 && bytes[2] == 0xFF) {
        return Format::Jpeg;
    }
    return Format::Other;
}

} // namespace

ImageInfo imageInfo(std::span<const std::uint8_t> bytes) {
    switch (formatOf(bytes)) {
    case Format::Png:
        return pngInfo(bytes);
    case Format::Jpeg:
        return jpegInfo(bytes);
    case Format::Other:
        break;
    }
    throw IoError("not a PNG or JPEG file");
}

Image decodeImage(std::span<const std::uint8_t> bytes) {
    switch (formatOf(bytes)) {
    case Format::Png:
        return decodePng(bytes);
    case Format::Jpeg:
        return decodeJpeg(bytes);
    case Format::Other:
        break;
    }
    throw IoError("not a PNG or JPEG file");
}

} // namespace shadelab::io
