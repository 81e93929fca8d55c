// SPDX-License-Identifier: MIT
// libFuzzer target: the MTL reader (geometry/MtlText.h) on arbitrary bytes. An OBJ model's
// material library is untrusted input like the model itself; every input must end in a list
// of materials or a std::runtime_error. The seeds are scripts/make-obj-models.py's libraries.

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string_view>

#include "geometry/MtlText.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    try {
        shadelab::geometry::parseMtl(text);
    } catch (const std::runtime_error&) {
        // the expected way to refuse an input
    }
    return 0;
}
