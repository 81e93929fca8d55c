// SPDX-License-Identifier: MIT
// libFuzzer target: the model-file parser (lighting/ModelFile.h) on arbitrary bytes. A .brdf
// file is a student's or a paper's text, read by every command and the grader; every input
// must end in a checked ModelFile or one ModelFileError. A file that parses is then put on a
// material and each parameter set to its default and read back, as the scene loader does.
// The seeds are tests/data's model files.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <string_view>

#include "lighting/ModelFile.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    try {
        auto file = std::make_shared<const shadelab::lighting::ModelFile>(
            shadelab::lighting::parseModelFile(text, "fuzz.brdf"));
        shadelab::lighting::Material material;
        shadelab::lighting::useModelFile(material, file);
        for (std::size_t i = 0; i < file->parameters.size(); ++i) {
            const auto& p = file->parameters[i];
            // A default the parser accepted is one the parameter allows.
            if (!shadelab::lighting::modelValueProblem(p, p.defaultValue).empty()) {
                std::abort();
            }
            shadelab::lighting::setModelFileValue(material, i, p.defaultValue);
        }
        (void)file->entry();
    } catch (const shadelab::lighting::ModelFileError&) {
        // the expected way to refuse an input
    }
    return 0;
}
