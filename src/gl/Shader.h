// SPDX-License-Identifier: MIT
#pragma once
// One compiled shader stage. A failed compile throws; a live Shader is always a valid one.

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "gl/Handle.h"

namespace shadelab::gl {

class ShaderError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

namespace detail {
void deleteShader(GLuint id);
}

std::string stageName(GLenum stage); // "vertex", "geometry", "fragment"

// Composed sources number file K's lines from K * lineBlock + 1 (see describeCompileLog).
inline constexpr std::size_t lineBlock = 100000;

class Shader {
public:
    // `source` may contain "#line K*lineBlock+1 K" directives; sourceNames[K] is then the file
    // that a driver's line refers to, so an error names the right file and line.
    Shader(GLenum stage, const std::string& source, const std::vector<std::string>& sourceNames);

    GLuint id() const { return handle_.id(); }
    GLenum stage() const { return stage_; }

private:
    Handle<detail::deleteShader> handle_;
    GLenum stage_;
};

// Turns a driver log ("0:12(5): error: ...") into "file:12: error: ..." lines. Exposed for tests.
std::string describeCompileLog(const std::string& log, const std::vector<std::string>& sourceNames);

} // namespace shadelab::gl
