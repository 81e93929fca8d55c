// SPDX-License-Identifier: MIT
#pragma once
// A model file: one lighting model in GLSL with the parameters it reads, in BRDF Explorer's
// analytic `.brdf` format (docs/model-files.md). This is the parser: text in, a checked
// ModelFile out, or one located error. No GL here; render/ModelFileProgram.h compiles it.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "lighting/Material.h"

namespace shadelab::lighting {

enum class ModelParameterType : std::uint8_t { Float, Bool, Colour };

// One line of the parameters section. A bool's range is [0, 1]; a colour's default is
// three channels, each in [0, 1]; a float's and a bool's default are in `defaultValue.x`.
struct ModelParameter {
    std::string name;
    ModelParameterType type = ModelParameterType::Float;
    float min = 0.0f;
    float max = 1.0f;
    glm::vec3 defaultValue{0.0f};
    int line = 0;   // where the file declares it, 1-based
    int column = 0; // of the name
};

// The two meanings of the shader section (docs/model-files.md): BRDF() is f in 1/sr, lit as
// pi f (N.L)+; lighting() is c(L) itself.
enum class ModelForm : std::uint8_t { Brdf, Lighting };

// A function defined at the top level of the shader section, where its name stands.
struct ModelFunction {
    std::string name;
    int line = 0;
    int column = 0;
};

struct ModelFile {
    std::string fileName; // as messages name it
    // Where it was read from, so it can be reloaded and saved as the same file: an absolute
    // path on disk, "builtin:NAME" for a file compiled into the binary, empty for bare text.
    std::filesystem::path path;
    std::vector<ModelParameter> parameters;
    std::string shader;      // the shader section, verbatim
    int shaderFirstLine = 0; // the file's line number of the shader text's first line
    ModelForm form = ModelForm::Brdf;
    bool hasAmbient = false;              // defines vec3 ambient(vec3 V, vec3 N)
    std::vector<ModelFunction> functions; // every top-level definition, in order

    // The parameter called `name`, or null; its index in `parameters` through indexOf.
    const ModelParameter* find(std::string_view name) const;
    std::optional<std::size_t> indexOf(std::string_view name) const;
    // The function that the engine calls: BRDF or lighting.
    const ModelFunction& entry() const;
    // Each parameter's default, in the order of `parameters` (a scalar in x).
    std::vector<glm::vec3> defaults() const;
};

// what() is one line, "FILE:LINE:COL: message" with the file's own line and column.
class ModelFileError : public std::runtime_error {
public:
    ModelFileError(const std::string& fileName, int line, int column, const std::string& message);
    int line() const { return line_; }
    int column() const { return column_; }

private:
    int line_;
    int column_;
};

// Throws ModelFileError on the first mistake.
ModelFile parseModelFile(std::string_view text, const std::string& fileName);
// Reads and parses a file of at most maxModelFileBytes; `fileName` names it in messages
// (the path itself when empty). Throws ModelFileError, also when it cannot be read.
inline constexpr std::size_t maxModelFileBytes = 1 << 20;
std::shared_ptr<const ModelFile> loadModelFile(const std::filesystem::path& path,
                                               const std::string& fileName = {});
// The functions defined at the top level of any GLSL text (the composer's own files too, to
// tell a file's function that would clash with one of them at link time), lines from 1.
std::vector<ModelFunction> glslFunctionDefinitions(const std::string& glsl);
// True for a `model` value that names a file rather than a built-in model.
bool isModelFileName(std::string_view model);

// The names a parameter may not take (lighting/GlslNames.cpp): GLSL's keywords and reserved
// words, its built-in functions and variables, and shadelab's reserved prefix.
bool isGlslKeyword(std::string_view name);
bool isGlslBuiltin(std::string_view name);
// Why `name` cannot be a parameter's name, or empty when it can.
std::string parameterNameProblem(std::string_view name);

std::string_view typeName(ModelParameterType type); // "float", "bool", "color"

// -- a model file on a material (lighting/ModelFileMaterial.cpp) ----------------------------

// A colour parameter named rd or ra: the texel multiplies it (docs/model-files.md, "Textures").
bool isTexturedColour(const ModelParameter& p);
// `material` drawn with `file`'s model, every parameter at its default; `shading` and the
// surface rows (emissive, opacity...) stay. A null file gives the built-in `model` back.
void useModelFile(Material& material, std::shared_ptr<const ModelFile> file);
// useModelFile, then each parameter that shares a name and kind with a row of
// lighting/Parameters.h (rd, ra, rs, h...) takes the material's value of that row where the
// file's range holds it: the file's model drawn with the material's colours.
void useModelFileKeeping(Material& material, std::shared_ptr<const ModelFile> file);
// One parameter's value by its index in file->parameters (a scalar in x, a bool 0 or 1).
void setModelFileValue(Material& material, std::size_t index, const glm::vec3& value);
glm::vec3 modelFileValue(const Material& material, std::size_t index);
// Whether `value` suits parameter `p` (its type and range); empty when it does, else what is
// allowed, e.g. "a number in [1, 512]".
std::string modelValueProblem(const ModelParameter& p, const glm::vec3& value);

} // namespace shadelab::lighting
