// SPDX-License-Identifier: MIT
#pragma once
// A model file's model on the GPU (docs/model-files.md). The file's shader section is a
// compilation unit of its own, linked beside each stage of the surface program: shadelab's
// constants, structs and helpers stay out of its scope (a file may define PI, Frame or
// schlick), and the driver counts the file's own lines. The surface stage calls it through
// REFLECT and AMBIENT exactly as it calls a built-in model's function (render/ShaderComposer.h).

#include <memory>
#include <string>
#include <vector>

#include "gl/Api.h"
#include "gl/Program.h"
#include "gl/Shader.h"
#include "lighting/Material.h"
#include "lighting/ModelFile.h"

namespace shadelab::render {

// The #defines that take the place of a built-in model's in a surface stage: REFLECT and
// AMBIENT name the adapters of modelFileAdapterGlsl, MODEL_FILE marks the program.
std::string modelFileDefines();
// Composed after models.glsl: the prototypes of the file unit's two entry points and the
// adapters from (MaterialParams, Frame) to them.
std::string modelFileAdapterGlsl();

// The file's unit: its parameters as uniforms (a colour named rd or ra as a variable that
// the entry point sets from the material, so the texture rule of docs/lighting.md holds), its
// shader section under #line so the driver counts the file's lines, and the entry points.
// `naming` is for the page, which composes the unit into a stage (ModelFileInline.h): the
// file's code renamed, its functions called by their new names, and its lines under a
// source-string number of their own.
struct UnitNaming {
    bool inlined = false;
    std::string shader; // the shader section as composed; empty: as the file writes it
    std::string brdf = "BRDF", lighting = "lighting", ambient = "ambient";
    std::string fileLine, entryLine; // the #line before the file's lines and the entry points
};
std::string composeModelFileUnit(const lighting::ModelFile& file, const UnitNaming& naming = {});

// Before compiling: a parameter or function of the file whose name one of the stages'
// `stageTexts` uses as a global (a uniform, a varying, a function) would clash at link time.
// Throws lighting::ModelFileError at the file's own name.
void checkModelFileNames(const lighting::ModelFile& file,
                         const std::vector<std::string>& stageTexts);

// Compiles the unit for `stage`; a compile error is lighting::ModelFileError, "FILE:LINE:COL:
// message", the first error of the driver's log in the file's own lines.
std::unique_ptr<gl::Shader> compileModelFileUnit(const lighting::ModelFile& file, GLenum stage);

// A link error of a program holding the file's unit, located where the log names one of the
// file's parameters or functions (else at the file's entry function).
[[noreturn]] void throwModelFileLinkError(const lighting::ModelFile& file,
                                          const gl::ShaderError& error);

// The uniform locations of the file's parameters in one linked program, and their upload.
class ModelFileUniforms {
public:
    ModelFileUniforms() = default;
    ModelFileUniforms(const gl::Program& program, const lighting::ModelFile& file);
    // The program must be in use; returns the number of glUniform calls made.
    std::size_t upload(const lighting::Material& material) const;

private:
    struct Slot {
        std::size_t index; // into the file's parameters and Material::fileValues
        GLint location;
        lighting::ModelParameterType type;
    };
    std::vector<Slot> slots_;
};

} // namespace shadelab::render
