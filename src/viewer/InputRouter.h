// SPDX-License-Identifier: MIT
#pragma once
// From input events to ViewerCommands: the window's GLFW callbacks and replayed events both come
// here, so a replay drives exactly what a person drives. The router knows what a key, a click
// and a drag mean (a press and release close together is a click, a marker under a left press
// grabs its light), and maps the cursor from screen coordinates to framebuffer pixels, which
// differ on a HiDPI screen. It changes nothing itself: every command goes to `apply`.

#include <deque>
#include <functional>
#include <optional>
#include <vector>

#include "platform/Window.h"
#include "viewer/ImGuiLayer.h"
#include "viewer/InputEvent.h"
#include "viewer/ViewerCommand.h"

struct GLFWwindow;

namespace shadelab::viewer {

class InputRouter {
public:
    // Carries a command out; false when it did not take (a press on no light's marker).
    using Apply = std::function<bool(const ViewerCommand&)>;

    // Installs the window's callbacks, which queue events for the next route().
    explicit InputRouter(platform::Window& window);
    InputRouter(const InputRouter&) = delete;
    InputRouter& operator=(const InputRouter&) = delete;

    // A replayed frame's events. With `toPanel`, ImGui sees the replayed pointer, and a press
    // or scroll over the panel stays the panel's, as a person's would.
    void replay(const std::vector<InputEvent>& events, bool toPanel);
    // Every queued event, in order, as commands.
    void route(const Apply& apply);
    // One event at once, as if it had come from the window.
    void handle(const InputEvent& event, const Apply& apply);

    // Whether the object gizmo is shown, which gives Esc its meaning (KeyBindings).
    void setGizmoShown(std::function<bool()> shown) { gizmoShown_ = std::move(shown); }
    // Whether an object is selected: then R and S choose the gizmo's handles.
    void setObjectSelected(std::function<bool()> selected) {
        objectSelected_ = std::move(selected);
    }

    // The pointer that ImGui sees in a replay (ImGuiLayer::Pointer); its wheel is per frame.
    ImGuiLayer::Pointer& replayedPointer() { return replayedPointer_; }

private:
    static void keyCallback(GLFWwindow* window, int key, int scancode, int action, int mods);
    static void buttonCallback(GLFWwindow* window, int button, int action, int mods);
    static void cursorCallback(GLFWwindow* window, double x, double y);
    static void scrollCallback(GLFWwindow* window, double dx, double dy);

    void key(int key, bool pressed, const Apply& apply);
    void button(int button, bool pressed, const Apply& apply);
    void cursorMove(double x, double y, const Apply& apply);
    std::optional<FramebufferPoint> cursorInPixels() const;
    static bool panelTakes(const InputEvent& event);
    void track(const InputEvent& event);

    platform::Window& window_;
    std::deque<InputEvent> pending_; // from the callbacks, handled at frame start
    ImGuiLayer::Pointer replayedPointer_;
    double cursorX_ = 0.0, cursorY_ = 0.0; // screen coordinates
    bool looking_ = false;                 // a left or right button down, not on a marker
    bool panning_ = false;                 // the middle button down
    bool holdingLight_ = false;            // a light's marker taken by a left press
    bool holdingGizmo_ = false;            // a gizmo handle taken by a left press
    bool controlHeld_ = false;             // for Ctrl+S
    bool shiftHeld_ = false;               // for Ctrl+Shift+Z and the gizmo's snapping
    std::function<bool()> gizmoShown_;
    std::function<bool()> objectSelected_;
    int pressedButton_ = -1;             // a press that may become a click
    double pressX_ = 0.0, pressY_ = 0.0; // where it went down
};

} // namespace shadelab::viewer
