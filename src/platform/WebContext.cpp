// SPDX-License-Identifier: MIT
#include "platform/WebContext.h"

#include <GLFW/glfw3.h>

#include <GLES3/gl3.h>

namespace shadelab::platform {

WebContext::WebContext(int width, int height) {
    if (glfwInit() != GLFW_TRUE) {
        throw ContextError("GLFW could not start in this browser");
    }
    glfwDefaultWindowHints();
    glfwWindowHint(GLFW_CLIENT_API, GLFW_OPENGL_ES_API);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 0);
    // As the desktop's offscreen framebuffer: 8-bit colour, 24-bit depth, no multisampling
    // and no alpha, so the page's pixels compare with `shadelab render` one for one.
    glfwWindowHint(GLFW_ALPHA_BITS, 0);
    glfwWindowHint(GLFW_DEPTH_BITS, 24);
    glfwWindowHint(GLFW_SAMPLES, 0);
    window_ = glfwCreateWindow(width, height, "shadelab", nullptr, nullptr);
    if (window_ == nullptr) {
        glfwTerminate();
        throw ContextError("this browser offers no WebGL2 context (Chrome, Firefox or Safari 15+ "
                           "do; is hardware acceleration off?)");
    }
    makeCurrent();
    info_.majorVersion = 3;
    info_.minorVersion = 0;
    info_.renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    info_.version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    info_.backend = "WebGL2 through emscripten's GLFW";
}

WebContext::~WebContext() {
    glfwDestroyWindow(window_);
    glfwTerminate();
}

void WebContext::makeCurrent() {
    glfwMakeContextCurrent(window_);
}

void WebContext::resize(int width, int height) {
    glfwSetWindowSize(window_, width, height);
}

} // namespace shadelab::platform
