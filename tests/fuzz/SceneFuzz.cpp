// SPDX-License-Identifier: MIT
// libFuzzer target: the scene loader on arbitrary bytes. Every input must end in a Scene or a
// SceneError; anything else (another exception, a crash, a sanitizer report, a timeout or
// memory past the fuzzer's limit) is a finding. The same entry point is replayed over the
// corpus by `make test` (ReplayMain.cpp), so every finding stays a regression test.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "scene/FiniteCheck.h"
#include "scene/SceneLoader.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    // A budget a few executions a second can afford: the default lets one input build 20
    // million triangles, which is legitimate but would make the fuzzer crawl.
    ::setenv("SHADELAB_MAX_TRIANGLES", "100000", 1);
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    try {
        // Mesh files resolve in a folder that does not exist: the OBJ loader has its own target.
        const shadelab::scene::Scene scene =
            shadelab::scene::parseScene(text, "fuzz.json", "/nonexistent-shadelab-fuzz");
        shadelab::scene::requireFiniteMatrices(scene, scene.size, 1.5);
    } catch (const shadelab::scene::SceneError&) {
        // the expected way to refuse an input
    }
    return 0;
}
