// SPDX-License-Identifier: MIT
#pragma once
// The browser's context: a WebGL2 context on the page's canvas, made through emscripten's GLFW
// (-sUSE_GLFW=3). It takes the place of HeadlessContext (EGL) and Window in the web build; the
// page's own HTML handles the input, so GLFW is only asked for the context.

#include "platform/Context.h"

struct GLFWwindow;

namespace shadelab::platform {

class WebContext final : public Context {
public:
    // Throws ContextError when the browser offers no WebGL2.
    WebContext(int width, int height);
    ~WebContext() override;
    WebContext(const WebContext&) = delete;
    WebContext& operator=(const WebContext&) = delete;

    void makeCurrent() override;
    const ContextInfo& info() const override { return info_; }
    // The drawing buffer's size in pixels (the canvas's width and height attributes).
    void resize(int width, int height);

private:
    GLFWwindow* window_ = nullptr;
    ContextInfo info_;
};

} // namespace shadelab::platform
