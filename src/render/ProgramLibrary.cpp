// SPDX-License-Identifier: MIT
#include "render/ProgramLibrary.h"

namespace shadelab::render {

ProgramLibrary::ProgramLibrary(std::unique_ptr<ShaderSources> sources)
    : sources_(std::move(sources)) {}

LightingProgram& ProgramLibrary::get(lighting::ModelId model, lighting::Shading shading,
                                     ShaderVariant variant) {
    const Key key{model, shading, variant};
    auto& slot = programs_[key];
    if (!slot) {
        try {
            slot = std::make_unique<LightingProgram>(*sources_, model, shading, variant);
        } catch (...) {
            programs_.erase(key);
            throw;
        }
    }
    return *slot;
}

} // namespace shadelab::render
