// SPDX-License-Identifier: MIT
#include "gl/Program.h"

#include <algorithm>
#include <cstdio>
#include <cstring>

#include <glm/gtc/type_ptr.hpp>

namespace shadelab::gl {

void detail::deleteProgram(GLuint id) {
    glDeleteProgram(id);
}

static GLuint createProgram() {
    const GLuint id = glCreateProgram();
    if (id == 0) {
        throw ShaderError("glCreateProgram failed");
    }
    return id;
}

Program::Program(std::span<const Shader* const> shaders, const std::string& label)
    : handle_(createProgram()), label_(label) {
    for (const Shader* shader : shaders) {
        glAttachShader(handle_.id(), shader->id());
    }
    glLinkProgram(handle_.id());
    for (const Shader* shader : shaders) {
        glDetachShader(handle_.id(), shader->id());
    }
    GLint ok = GL_FALSE;
    glGetProgramiv(handle_.id(), GL_LINK_STATUS, &ok);
    if (ok != GL_TRUE) {
        GLint length = 0;
        glGetProgramiv(handle_.id(), GL_INFO_LOG_LENGTH, &length);
        std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
        glGetProgramInfoLog(handle_.id(), length, nullptr, log.data());
        log.resize(std::strlen(log.c_str()));
        std::string oneLine = log;
        std::replace(oneLine.begin(), oneLine.end(), '\n', ' ');
        throw ShaderError("the program " + label + " failed to link: " + oneLine, log);
    }
}

GLint Program::uniformLocation(const std::string& name) const {
    return glGetUniformLocation(handle_.id(), name.c_str());
}

GLint Program::requiredUniform(const std::string& name) const {
    const GLint location = uniformLocation(name);
#ifndef NDEBUG
    if (location < 0) {
        std::fprintf(stderr,
                     "shadelab: warning: the program %s has no active uniform %s (misspelt, or "
                     "no longer used by its shaders)\n",
                     label_.c_str(), name.c_str());
    }
#endif
    return location;
}

void Program::set(GLint location, const glm::vec2& value) {
    glUniform2fv(location, 1, glm::value_ptr(value));
}
void Program::set(GLint location, const glm::vec3& value) {
    glUniform3fv(location, 1, glm::value_ptr(value));
}
void Program::set(GLint location, const glm::mat3& value) {
    glUniformMatrix3fv(location, 1, GL_FALSE, glm::value_ptr(value));
}
void Program::set(GLint location, const glm::mat4& value) {
    glUniformMatrix4fv(location, 1, GL_FALSE, glm::value_ptr(value));
}

} // namespace shadelab::gl
