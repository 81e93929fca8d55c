#pragma once
// Dear ImGui over a GLFW window, as one RAII object: made after the window, gone before it.

struct GLFWwindow;

namespace shadelab::viewer {

class ImGuiLayer {
public:
    // Chains ImGui's GLFW callbacks after any the viewer has installed already.
    explicit ImGuiLayer(GLFWwindow* window);
    ~ImGuiLayer();
    ImGuiLayer(const ImGuiLayer&) = delete;
    ImGuiLayer& operator=(const ImGuiLayer&) = delete;

    void beginFrame();
    // Draws what was built since beginFrame() into the bound (default) framebuffer.
    void endFrame();

    // Whether ImGui wants the mouse / keyboard for itself (the cursor is over the panel, a
    // text field has focus): then the camera must not react to the same event.
    static bool wantsMouse();
    static bool wantsKeyboard();
};

} // namespace shadelab::viewer
