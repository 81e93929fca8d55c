// SPDX-License-Identifier: MIT
#include "platform/DebugOutput.h"

#include <cstdio>

#include <epoxy/gl.h>

namespace shadelab::platform {

namespace {
std::size_t errors = 0;
} // namespace

std::size_t debugErrorCount() {
    return errors;
}

static void GLAPIENTRY printMessage(GLenum source, GLenum type, GLuint, GLenum severity, GLsizei,
                                    const GLchar* message, const void*) {
    if (severity == GL_DEBUG_SEVERITY_NOTIFICATION) {
        return; // the driver's chatter; errors and warnings are what a developer needs
    }
    // A shader that does not compile is reported through its info log, which gl::Shader reads
    // and throws with; the count is of the API's errors, which nothing else reports.
    if (type == GL_DEBUG_TYPE_ERROR && source != GL_DEBUG_SOURCE_SHADER_COMPILER) {
        ++errors;
    }
    std::fprintf(stderr, "GL debug (%s): %s\n", type == GL_DEBUG_TYPE_ERROR ? "error" : "warning",
                 message);
}

bool installDebugOutput() {
    if (!(epoxy_gl_version() >= 43 || epoxy_has_gl_extension("GL_KHR_debug"))) {
        return false;
    }
    glEnable(GL_DEBUG_OUTPUT);
    glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
    glDebugMessageCallback(printMessage, nullptr);
    return true;
}

} // namespace shadelab::platform
