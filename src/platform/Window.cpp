// SPDX-License-Identifier: MIT
#include "platform/Window.h"

#include <string>

#include <epoxy/gl.h>
// epoxy provides the GL declarations; GLFW must not include the system's GL header as well.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "platform/DebugOutput.h"

namespace shadelab::platform {

namespace {

// GLFW reports failures through a callback, not a return value; the last message is kept so
// the one-line error can say what GLFW said (e.g. "X11: The DISPLAY environment variable is
// missing") instead of printing it on a line of its own.
std::string& lastGlfwError() {
    static std::string message;
    return message;
}

void recordError(int, const char* description) {
    lastGlfwError() = description;
}

const char* const renderHint = "; `shadelab render` draws the same picture headless to a PNG";

GLFWwindow* createWindow(const Window::Options& options, int major, int minor) {
    glfwDefaultWindowHints();
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, major);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, minor);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, options.debug ? GLFW_TRUE : GLFW_FALSE);
    // The same 8-bit RGBA + 24-bit depth as the offscreen framebuffer, and with samples = 1 no
    // multisampling, so a window screenshot compares with a headless render pixel for pixel.
    glfwWindowHint(GLFW_RED_BITS, 8);
    glfwWindowHint(GLFW_GREEN_BITS, 8);
    glfwWindowHint(GLFW_BLUE_BITS, 8);
    glfwWindowHint(GLFW_DEPTH_BITS, 24);
    glfwWindowHint(GLFW_STENCIL_BITS, 8); // the selection's outline (render/OverlayPass)
    glfwWindowHint(GLFW_SAMPLES, options.samples > 1 ? options.samples : 0);
    glfwWindowHint(GLFW_SRGB_CAPABLE, GLFW_FALSE);
    return glfwCreateWindow(options.width, options.height, options.title.c_str(), nullptr, nullptr);
}

} // namespace

Window::Window(Options options) {
#ifndef NDEBUG
    options.debug = true;
#endif
    glfwSetErrorCallback(recordError);
    lastGlfwError().clear();
    if (glfwInit() != GLFW_TRUE) {
        const std::string reason = lastGlfwError().empty() ? "glfwInit failed" : lastGlfwError();
        throw ContextError("cannot open a window (no display? " + reason + ")" + renderHint);
    }
    window_ = createWindow(options, 4, 5);
    if (window_ == nullptr) {
        window_ = createWindow(options, 3, 3);
    }
    if (window_ == nullptr) {
        const std::string reason = lastGlfwError();
        glfwTerminate();
        throw ContextError("the display offers no OpenGL 3.3 core context (" + reason + ")" +
                           renderHint);
    }
    makeCurrent();
    glfwSwapInterval(options.vsync ? 1 : 0);
    info_.majorVersion = glfwGetWindowAttrib(window_, GLFW_CONTEXT_VERSION_MAJOR);
    info_.minorVersion = glfwGetWindowAttrib(window_, GLFW_CONTEXT_VERSION_MINOR);
    info_.renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    info_.version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    info_.backend = std::string("GLFW ") + glfwGetVersionString();
    if (options.debug) {
        installDebugOutput();
    }
}

Window::~Window() {
    glfwDestroyWindow(window_);
    glfwTerminate();
}

void Window::makeCurrent() {
    glfwMakeContextCurrent(window_);
}

FramebufferSize Window::framebufferSize() const {
    FramebufferSize size;
    glfwGetFramebufferSize(window_, &size.width, &size.height);
    return size;
}

void Window::setSize(int width, int height) {
    glfwSetWindowSize(window_, width, height);
}

bool Window::shouldClose() const {
    return glfwWindowShouldClose(window_) == GLFW_TRUE;
}

void Window::requestClose() {
    glfwSetWindowShouldClose(window_, GLFW_TRUE);
}

void Window::swapBuffers() {
    glfwSwapBuffers(window_);
}

void Window::pollEvents() {
    glfwPollEvents();
}

void Window::waitEvents(double timeoutSeconds) {
    if (timeoutSeconds < 0.0) {
        glfwWaitEvents();
    } else if (timeoutSeconds > 0.0) {
        glfwWaitEventsTimeout(timeoutSeconds);
    } else {
        glfwPollEvents();
    }
}

} // namespace shadelab::platform
