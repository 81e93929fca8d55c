// SPDX-License-Identifier: MIT
#pragma once
// RGBA8 pixels to PNG bytes with libpng at zlib's fastest level. stb's writer spent longer on
// a 1280x720 frame than rendering it (its own deflate, every filter tried on every row); a
// render's flat colours compress nearly as well at level 1, in a fraction of the time.

#include <cstdint>
#include <vector>

#include "io/Image.h"

namespace shadelab::io {

// Empty on failure (libpng reports nothing more useful than "out of memory").
std::vector<std::uint8_t> encodePng(const Image& image);

} // namespace shadelab::io
