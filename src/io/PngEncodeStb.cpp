// SPDX-License-Identifier: MIT
// encodePng for the browser build, with stb's writer: slower than libpng (PngEncode.h says
// why the desktop does not use it), but emscripten offers no libpng offline, and the page
// saves its PNGs from the canvas, so this only backs io::writePng there.

#include "io/PngEncode.h"

// Debian links stb's compiled library on the desktop; the browser build compiles it here.
#define STB_IMAGE_IMPLEMENTATION
#include <stb_image.h>
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb_image_write.h>

namespace shadelab::io {

namespace {
void append(void* context, void* data, int size) {
    auto* out = static_cast<std::vector<std::uint8_t>*>(context);
    const auto* bytes = static_cast<const std::uint8_t*>(data);
    out->insert(out->end(), bytes, bytes + size);
}
} // namespace

std::vector<std::uint8_t> encodePng(const Image& image) {
    std::vector<std::uint8_t> out;
    const int ok = stbi_write_png_to_func(append, &out, image.width(), image.height(), 4,
                                          image.bytes().data(), image.width() * 4);
    if (ok == 0) {
        out.clear();
    }
    return out;
}

} // namespace shadelab::io
