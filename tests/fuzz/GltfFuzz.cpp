// SPDX-License-Identifier: MIT
// libFuzzer target: the glTF loader on arbitrary bytes, as a .glb when they start with "glTF"
// and as a .gltf otherwise: tinygltf's parser (compiled in and instrumented in the fuzz build),
// then our checks of every index and range and the mesh builder. No file is ever opened: every
// uri is "not found", as a file outside the model's folder would be. Every input must end in a
// model or a std::runtime_error. The seeds are scripts/make-gltf-models.py's.

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "geometry/GltfModel.h"
#include "geometry/RegularFile.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace shadelab::geometry;
    const std::vector<std::uint8_t> bytes(data, data + size);
    const bool binary = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
    GltfSources sources;
    sources.read = [](const std::string&, std::size_t) -> std::vector<std::uint8_t> {
        throw FileReadError(FileReadError::Reason::NotFound, "no such file");
    };
    // The scene loader charges its budget here; so does the fuzzer, smaller.
    sources.charge = [](GltfCharge what, std::uint64_t amount) {
        if (amount > (what == GltfCharge::Triangles ? 200000u : 10000u)) {
            throw std::runtime_error("over the fuzzer's budget");
        }
    };
    sources.limits.dataUriBytes = 1u << 20;
    try {
        loadGltf(bytes, binary, sources);
    } catch (const std::runtime_error&) {
        // the expected way to refuse an input
    }
    return 0;
}
