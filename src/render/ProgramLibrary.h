// SPDX-License-Identifier: MIT
#pragma once
// model x shading -> LightingProgram. Each program is built once, when first needed, so a
// render of one model never pays for compiling the other 23.

#include <map>
#include <memory>
#include <tuple>
#include <utility>

#include "render/LightingProgram.h"
#include "render/ShaderSources.h"

namespace shadelab::render {

class ProgramLibrary {
public:
    explicit ProgramLibrary(std::unique_ptr<ShaderSources> sources);

    // Builds on first use; throws gl::ShaderError on a compile or link error.
    LightingProgram& get(lighting::ModelId model, lighting::Shading shading,
                         ShaderVariant variant = {});

    std::size_t builtCount() const { return programs_.size(); }
    // Where the GLSL comes from now; the sky's programs are composed from the same files.
    const ShaderSources& sources() const { return *sources_; }
    template <typename Visit> void forEach(Visit visit) {
        for (auto& [key, program] : programs_) {
            visit(*program);
        }
    }

private:
    std::unique_ptr<ShaderSources> sources_;
    using Key = std::tuple<lighting::ModelId, lighting::Shading, ShaderVariant>;
    std::map<Key, std::unique_ptr<LightingProgram>> programs_;
};

} // namespace shadelab::render
