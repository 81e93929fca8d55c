// SPDX-License-Identifier: MIT
// libFuzzer target: the OBJ loader on arbitrary bytes: sanitizeObj, then tinyobjloader (compiled
// in and instrumented in the fuzz build), the ear clipper and the mesh builder on what it keeps,
// warnings included. Every input must end in a mesh or a std::runtime_error. The seeds include
// the quirk files of scripts/make-obj-quirks.py (corpus/obj/quirk-*).

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "geometry/Meshes.h"
#include "geometry/ObjText.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    try {
        const shadelab::geometry::ObjText obj = shadelab::geometry::sanitizeObj(text);
        // The scene loader checks the triangle budget here; so does the fuzzer, smaller.
        if (obj.triangles <= 100000) {
            std::vector<std::string> warnings;
            shadelab::geometry::loadObj(obj, {}, &warnings);
        }
    } catch (const std::runtime_error&) {
        // the expected way to refuse an input
    }
    return 0;
}
