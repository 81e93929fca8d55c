// SPDX-License-Identifier: MIT
#pragma once
// A model file's unit inside a stage's own source, for GLSL ES 3.00 (the page), which links
// one shader object per stage (gl::Capabilities::separateShaderUnits is false there). In one
// source the file's names would meet shadelab's (a file's own PI beside models.glsl's, its
// own reflect() beside the built-in, which GLSL ES may not redefine), so every name the file
// defines at the top level (functions, constants, structs) is renamed with a prefix, in the
// whole shader section. The file's lines keep their numbers under a source-string number of
// their own, so an error is still the file's FILE:LINE:COL (docs/model-files.md).

#include <set>
#include <string>

#include "gl/Shader.h"
#include "lighting/ModelFile.h"

namespace shadelab::render {

// The file's line L is numbered inlinedFileLines + L, the entry points from inlinedEntryLines,
// past every block the composer gives its own files (gl::lineBlock each), and under source
// strings of their own too: ANGLE reports both, Mesa the line alone.
inline constexpr int inlinedFileSource = 9000;
inline constexpr int inlinedEntrySource = 9001;
inline constexpr long inlinedFileLines = inlinedFileSource * static_cast<long>(gl::lineBlock);
inline constexpr long inlinedEntryLines = inlinedEntrySource * static_cast<long>(gl::lineBlock);

// The names `shader` defines at its top level: functions, constants and structs.
std::set<std::string> topLevelNames(const std::string& shader);
// Every identifier of `shader` that is in `names` (and not after a '.') with `prefix` before it.
std::string renameIdentifiers(const std::string& shader, const std::set<std::string>& names,
                              const std::string& prefix);
// The unit as composed into a stage: no #version, the file's names renamed.
std::string inlinedModelFileUnit(const lighting::ModelFile& file);
// A stage's compile error: lighting::ModelFileError at the file's line where the driver's
// log names the file's source string (or its entry function for the entry points'); else
// the error itself again.
[[noreturn]] void throwInlinedModelFileError(const lighting::ModelFile& file,
                                             const gl::ShaderError& error);

} // namespace shadelab::render
