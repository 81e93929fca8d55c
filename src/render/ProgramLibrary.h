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
    // With `file`, the program of that model file (lighting::ModelFileError on a mistake in
    // it); one per file object, so a file read again is compiled again.
    LightingProgram& get(lighting::ModelId model, lighting::Shading shading,
                         ShaderVariant variant = {},
                         const std::shared_ptr<const lighting::ModelFile>& file = nullptr);
    // The program that draws `material` (its model file, if it has one).
    LightingProgram& get(const lighting::Material& material, ShaderVariant variant = {}) {
        return get(material.model, material.shading, variant, material.file);
    }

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
    using Key = std::tuple<lighting::ModelId, lighting::Shading, ShaderVariant,
                           std::shared_ptr<const lighting::ModelFile>>;
    std::map<Key, std::unique_ptr<LightingProgram>> programs_;
};

} // namespace shadelab::render
