// libFuzzer target: the OBJ loader on arbitrary bytes: sanitizeObj, then tinyobjloader and the
// mesh builder on what it keeps. Every input must end in a mesh or a std::runtime_error.

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string_view>

#include "geometry/Meshes.h"
#include "geometry/ObjText.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    try {
        const shadelab::geometry::ObjText obj = shadelab::geometry::sanitizeObj(text);
        // The scene loader checks the triangle budget here; so does the fuzzer, smaller.
        if (obj.triangles <= 100000) {
            shadelab::geometry::loadObj(obj);
        }
    } catch (const std::runtime_error&) {
        // the expected way to refuse an input
    }
    return 0;
}
