// SPDX-License-Identifier: MIT
#include "platform/DebugOutput.h"

#include <cstdio>

#include <epoxy/gl.h>

namespace shadelab::platform {

static void GLAPIENTRY printMessage(GLenum, GLenum type, GLuint, GLenum severity, GLsizei,
                                    const GLchar* message, const void*) {
    if (severity == GL_DEBUG_SEVERITY_NOTIFICATION) {
        return; // the driver's chatter; errors and warnings are what a developer needs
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
