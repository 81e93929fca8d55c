// SPDX-License-Identifier: MIT
// libFuzzer target: the texture decoder on arbitrary bytes, as the scene loader calls it:
// the header first (so the texel budget is checked before anything is allocated), then the
// image. Every input must end in an image or an io::IoError.

#include <cstddef>
#include <cstdint>
#include <span>

#include "io/ImageDecode.h"
#include "io/PngFile.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::span<const std::uint8_t> bytes(data, size);
    try {
        const shadelab::io::ImageInfo info = shadelab::io::imageInfo(bytes);
        // The loader refuses larger images from their header; the fuzzer, smaller still.
        if (static_cast<std::uint64_t>(info.width) * static_cast<std::uint64_t>(info.height) <=
            1u << 20) {
            shadelab::io::decodeImage(bytes);
        }
    } catch (const shadelab::io::IoError&) {
        // the expected way to refuse an input
    }
    return 0;
}
