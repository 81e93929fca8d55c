// SPDX-License-Identifier: MIT
#include "gl/Shader.h"

#include <algorithm>
#include <cstring>
#include <regex>
#include <sstream>

namespace shadelab::gl {

void detail::deleteShader(GLuint id) {
    glDeleteShader(id);
}

std::string stageName(GLenum stage) {
    switch (stage) {
    case GL_VERTEX_SHADER:
        return "vertex";
    case GL_GEOMETRY_SHADER:
        return "geometry";
    case GL_FRAGMENT_SHADER:
        return "fragment";
    default:
        return "unknown";
    }
}

std::string describeCompileLog(const std::string& log,
                               const std::vector<std::string>& sourceNames) {
    // Mesa writes "S:L(C): error: ..."; NVIDIA writes "S(L) : error ...". Both start with the
    // source-string number, which our #line directives make an index into sourceNames.
    static const std::regex location(R"(^\s*(\d+)[:(](\d+)[)(]?(?:\d+\))?\s*:?\s*(.*)$)");
    std::istringstream lines(log);
    std::string line, out;
    while (std::getline(lines, line)) {
        if (line.empty()) {
            continue;
        }
        std::smatch m;
        if (std::regex_match(line, m, location)) {
            // A driver that ignores #line's source number (Mesa) still reports the line, which
            // carries the file index as line / lineBlock.
            const std::size_t rawLine = std::stoul(m[2]);
            std::size_t index = std::stoul(m[1]);
            if (index == 0 && rawLine > lineBlock) {
                index = rawLine / lineBlock;
            }
            const std::string file = index < sourceNames.size() ? sourceNames[index] : m[1].str();
            out += (out.empty() ? "" : " | ") + file + ":" + std::to_string(rawLine % lineBlock) +
                   ": " + m[3].str();
        } else {
            out += (out.empty() ? "" : " | ") + line;
        }
    }
    return out;
}

static GLuint createShader(GLenum stage) {
    const GLuint id = glCreateShader(stage);
    if (id == 0) {
        throw ShaderError("glCreateShader failed for the " + stageName(stage) + " stage");
    }
    return id;
}

Shader::Shader(GLenum stage, const std::string& source, const std::vector<std::string>& sourceNames)
    : handle_(createShader(stage)), stage_(stage) {
    const char* text = source.c_str();
    glShaderSource(handle_.id(), 1, &text, nullptr);
    glCompileShader(handle_.id());
    GLint ok = GL_FALSE;
    glGetShaderiv(handle_.id(), GL_COMPILE_STATUS, &ok);
    if (ok != GL_TRUE) {
        GLint length = 0;
        glGetShaderiv(handle_.id(), GL_INFO_LOG_LENGTH, &length);
        std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
        glGetShaderInfoLog(handle_.id(), length, nullptr, log.data());
        log.resize(std::strlen(log.c_str()));
        throw ShaderError("the " + stageName(stage) +
                          " shader failed to compile: " + describeCompileLog(log, sourceNames));
    }
}

} // namespace shadelab::gl
