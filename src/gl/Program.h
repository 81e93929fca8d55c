// SPDX-License-Identifier: MIT
#pragma once
// A linked program. Uniform locations are looked up once, after linking, by the typed
// wrappers in render/; nothing here looks a name up per frame.

#include <initializer_list>
#include <span>
#include <string>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "gl/Shader.h"

namespace shadelab::gl {

namespace detail {
void deleteProgram(GLuint id);
}

class Program {
public:
    // `label` names the program in a link error, e.g. "phong/gouraud".
    Program(std::initializer_list<const Shader*> shaders, const std::string& label)
        : Program(std::span<const Shader* const>(shaders.begin(), shaders.size()), label) {}
    // Any number of shaders, several of one stage among them (a model file's own unit beside
    // the surface stage that calls it, render/ModelFileProgram.h).
    Program(std::span<const Shader* const> shaders, const std::string& label);

    GLuint id() const { return handle_.id(); }
    void use() const { glUseProgram(handle_.id()); }

    // -1 for a uniform the driver optimised away; setting -1 is a harmless no-op in GL.
    GLint uniformLocation(const std::string& name) const;
    // The same for a uniform the program always uses: in a debug build, -1 prints a warning
    // naming the program and the uniform (a misspelt name, or a shader that stopped using it),
    // which uniformLocation() cannot, since variants optimise uniforms away by design.
    GLint requiredUniform(const std::string& name) const;

    // Typed setters; the program must be in use.
    static void set(GLint location, float value) { glUniform1f(location, value); }
    static void set(GLint location, int value) { glUniform1i(location, value); }
    static void set(GLint location, const glm::vec2& value);
    static void set(GLint location, const glm::vec3& value);
    static void set(GLint location, const glm::mat3& value);
    static void set(GLint location, const glm::mat4& value);

private:
    Handle<detail::deleteProgram> handle_;
    std::string label_; // for requiredUniform's warning
};

} // namespace shadelab::gl
