// SPDX-License-Identifier: MIT
#pragma once
// Decoding PNG and JPEG images held in memory, for textures: PNG by libpng, JPEG by
// libjpeg-turbo (Decoders.h), both hardened and fuzzed upstream.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

#include "io/Image.h"

namespace shadelab::io {

struct ImageInfo {
    int width = 0;
    int height = 0;
};

// Reads only the header, so a caller can check the size before anything is allocated.
// Throws IoError with the reason ("not a PNG or JPEG file", "corrupt PNG header (...)").
ImageInfo imageInfo(std::span<const std::uint8_t> bytes);

// The whole image as RGBA, row 0 at the top, values as stored (sRGB-encoded for a photo or a
// texture). Throws IoError with the decoder's reason for a corrupt or truncated file, and for
// a JPEG that the decoder could only read with warnings (corrupt or missing data).
Image decodeImage(std::span<const std::uint8_t> bytes);

} // namespace shadelab::io
