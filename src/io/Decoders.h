// SPDX-License-Identifier: MIT
#pragma once
// The two decoders behind ImageDecode.h, each a hardened library that OSS-Fuzz fuzzes and
// Debian patches: PNG by libpng, JPEG by libjpeg-turbo. Both give stored 8-bit values as
// RGBA (no gamma or colour management: sRGB-encoded texels stay sRGB-encoded, as before), and
// throw IoError with the library's reason for a corrupt or truncated file.

#include <cstdint>
#include <span>

#include "io/Image.h"
#include "io/ImageDecode.h"

namespace shadelab::io {

// The largest side either decoder accepts, whatever the header says: the loader's own limit
// (8192) is lower, and the fuzz target's lower still.
inline constexpr int maxDecodedSide = 16384;

ImageInfo pngInfo(std::span<const std::uint8_t> bytes);
Image decodePng(std::span<const std::uint8_t> bytes);

ImageInfo jpegInfo(std::span<const std::uint8_t> bytes);
Image decodeJpeg(std::span<const std::uint8_t> bytes);

} // namespace shadelab::io
