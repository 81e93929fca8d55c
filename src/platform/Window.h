// SPDX-License-Identifier: MIT
#pragma once
// A GLFW window with its own GL context: GL 4.5 core, falling back to 3.3 core.
//
// GLFW types stay out of this header, so only the viewer's own files see <GLFW/glfw3.h>.
// One Window at a time owns GLFW (glfwInit in the constructor, glfwTerminate in the
// destructor); the viewer never needs two.

#include <string>

#include "platform/Context.h"

struct GLFWwindow;

namespace shadelab::platform {

struct FramebufferSize {
    int width = 0; // pixels, which differ from window coordinates on a HiDPI screen
    int height = 0;
};

class Window final : public Context {
public:
    struct Options {
        int width = 1280; // window size in screen coordinates
        int height = 720;
        std::string title = "shadelab";
        bool vsync = true;  // off for --frames, where waiting for the screen is wasted time
        bool debug = false; // KHR_debug messages to stderr; on by default in debug builds
        int samples = 1;    // MSAA samples of the default framebuffer; 1 = none
    };

    // Throws ContextError with a one-line message when there is no display or no suitable
    // GL; the message suggests `shadelab render`, which needs neither.
    explicit Window(Options options);
    ~Window() override;
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;

    void makeCurrent() override;
    const ContextInfo& info() const override { return info_; }

    GLFWwindow* handle() const { return window_; }
    FramebufferSize framebufferSize() const;
    void setSize(int width, int height); // screen coordinates, like Options
    bool shouldClose() const;
    void requestClose();
    void swapBuffers();
    void pollEvents();

private:
    GLFWwindow* window_ = nullptr;
    ContextInfo info_;
};

} // namespace shadelab::platform
