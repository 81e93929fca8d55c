// SPDX-License-Identifier: MIT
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

    // Where a replay has put the pointer, for --frames runs: ImGui then sees the replayed
    // cursor and buttons instead of the real (absent) user's.
    struct Pointer {
        double x = 0.0, y = 0.0; // window coordinates
        bool down[3] = {};       // GLFW's left, right, middle
        double wheel = 0.0;      // notches since the last frame
    };

    void beginFrame(const Pointer* replayed = nullptr);
    // Draws what was built since beginFrame() into the bound (default) framebuffer.
    void endFrame();

    // Whether ImGui wants the mouse / keyboard for itself (the cursor is over the panel, a
    // text field has focus): then the camera must not react to the same event.
    static bool wantsMouse();
    static bool wantsKeyboard();
    // Whether a widget is held (a slider being dragged): its edits are one undo step.
    static bool anyItemActive();
};

} // namespace shadelab::viewer
