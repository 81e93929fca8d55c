// SPDX-License-Identifier: MIT
#include "viewer/InputRouter.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "viewer/KeyBindings.h"
#include "viewer/SceneInteraction.h"

namespace shadelab::viewer {
namespace {

InputRouter& routerOf(GLFWwindow* window) {
    return *static_cast<InputRouter*>(glfwGetWindowUserPointer(window));
}

} // namespace

InputRouter::InputRouter(platform::Window& window) : window_(window) {
    GLFWwindow* handle = window.handle();
    glfwSetWindowUserPointer(handle, this);
    // Installed before ImGui's, which then calls these after its own handling.
    glfwSetKeyCallback(handle, keyCallback);
    glfwSetMouseButtonCallback(handle, buttonCallback);
    glfwSetCursorPosCallback(handle, cursorCallback);
    glfwSetScrollCallback(handle, scrollCallback);
}

void InputRouter::keyCallback(GLFWwindow* window, int key, int, int action, int) {
    if (action == GLFW_REPEAT) {
        return; // held keys are tracked as held; repeats would re-trigger Tab or R
    }
    const bool pressed = action == GLFW_PRESS;
    // A release always goes through, so a key pressed before the cursor entered the panel
    // cannot stay held for ever.
    if (pressed && ImGuiLayer::wantsKeyboard()) {
        return;
    }
    routerOf(window).pending_.push_back({.kind = InputKind::Key, .key = key, .pressed = pressed});
}

void InputRouter::buttonCallback(GLFWwindow* window, int button, int action, int) {
    const bool pressed = action == GLFW_PRESS;
    if (pressed && ImGuiLayer::wantsMouse()) {
        return;
    }
    routerOf(window).pending_.push_back(
        {.kind = InputKind::MouseButton, .button = button, .pressed = pressed});
}

void InputRouter::cursorCallback(GLFWwindow* window, double x, double y) {
    routerOf(window).pending_.push_back({.kind = InputKind::CursorMove, .x = x, .y = y});
}

void InputRouter::scrollCallback(GLFWwindow* window, double, double dy) {
    if (ImGuiLayer::wantsMouse()) {
        return;
    }
    routerOf(window).pending_.push_back({.kind = InputKind::Scroll, .y = dy});
}

void InputRouter::replay(const std::vector<InputEvent>& events, bool toPanel) {
    replayedPointer_.wheel = 0.0;
    for (const InputEvent& event : events) {
        if (toPanel) {
            track(event);
            if (panelTakes(event)) {
                continue; // the panel has it, as a person's click on the panel would be
            }
        }
        pending_.push_back(event);
    }
}

void InputRouter::route(const Apply& apply) {
    while (!pending_.empty()) {
        const InputEvent event = pending_.front();
        pending_.pop_front();
        handle(event, apply);
    }
}

void InputRouter::handle(const InputEvent& event, const Apply& apply) {
    switch (event.kind) {
    case InputKind::Key:
        key(event.key, event.pressed, apply);
        break;
    case InputKind::MouseButton:
        if (event.button == GLFW_MOUSE_BUTTON_MIDDLE) {
            panning_ = event.pressed;
        } else {
            button(event.button, event.pressed, apply);
        }
        break;
    case InputKind::CursorMove:
        cursorMove(event.x, event.y, apply);
        break;
    case InputKind::Scroll:
        apply(Zoom{event.y});
        break;
    case InputKind::Resize:
        apply(ResizeWindow{static_cast<int>(event.x), static_cast<int>(event.y)});
        break;
    }
}

void InputRouter::key(int key, bool pressed, const Apply& apply) {
    if (isControlKey(key)) {
        controlHeld_ = pressed;
        return;
    }
    if (isShiftKey(key)) {
        shiftHeld_ = pressed;
        return;
    }
    // A key let go is released whatever Ctrl or the gizmo is doing, so nothing stays held
    // for ever (an S held to fly back while the gizmo came up).
    const bool gizmo = pressed && gizmoShown_ && gizmoShown_();
    const bool selection = pressed && objectSelected_ && objectSelected_();
    std::optional<ViewerCommand> command =
        commandForKey(key, controlHeld_ && pressed, shiftHeld_ && pressed, gizmo, selection);
    if (!command) {
        return;
    }
    if (auto* hold = std::get_if<HoldMove>(&*command)) {
        hold->held = pressed;
        apply(*command);
    } else if (pressed) {
        apply(*command); // every other command acts once, on the press
    }
}

void InputRouter::button(int button, bool pressed, const Apply& apply) {
    if (button != GLFW_MOUSE_BUTTON_LEFT && button != GLFW_MOUSE_BUTTON_RIGHT) {
        return;
    }
    // A left press on a light's marker takes hold of the light; its release lets go, and
    // neither turns the camera nor clicks.
    if (!pressed && (holdingLight_ || holdingGizmo_)) {
        apply(holdingLight_ ? ViewerCommand(ReleaseLight{}) : ViewerCommand(ReleaseGizmo{}));
        holdingLight_ = holdingGizmo_ = false;
        pressedButton_ = -1;
        return;
    }
    // A left press on a marker takes its light, else one on a gizmo handle takes the handle.
    if (pressed && button == GLFW_MOUSE_BUTTON_LEFT) {
        const auto at = cursorInPixels();
        if (at && apply(GrabLight{*at})) {
            holdingLight_ = true;
            return;
        }
        if (at && apply(GrabGizmo{*at})) {
            holdingGizmo_ = true;
            return;
        }
    }
    looking_ = pressed;
    if (pressed) {
        pressedButton_ = button;
        pressX_ = cursorX_;
        pressY_ = cursorY_;
        return;
    }
    // A release near its press is a click; farther away it ends a look-around drag.
    const double dx = cursorX_ - pressX_, dy = cursorY_ - pressY_;
    const double slop = SceneInteraction::clickSlopPixels;
    const bool isClick = button == pressedButton_ && dx * dx + dy * dy <= slop * slop;
    pressedButton_ = -1;
    if (isClick) {
        if (const auto at = cursorInPixels()) {
            apply(Click{button == GLFW_MOUSE_BUTTON_LEFT, *at});
        }
    }
}

void InputRouter::cursorMove(double x, double y, const Apply& apply) {
    const double dx = x - cursorX_, dy = y - cursorY_;
    cursorX_ = x;
    cursorY_ = y;
    if (holdingLight_) {
        const auto at = cursorInPixels();
        // A scene change lets go of the light; the router then lets go too.
        if (at && !apply(DragLight{*at})) {
            holdingLight_ = false;
        }
        return;
    }
    if (holdingGizmo_) {
        const auto at = cursorInPixels();
        if (at && !apply(DragGizmo{*at, shiftHeld_})) {
            holdingGizmo_ = false;
        }
        return;
    }
    if (looking_) {
        apply(Look{dx, dy});
    } else if (panning_) {
        apply(Pan{dx, dy});
    }
}

std::optional<FramebufferPoint> InputRouter::cursorInPixels() const {
    // The cursor is in screen coordinates; the picture is in framebuffer pixels (they differ
    // on a HiDPI screen).
    const platform::FramebufferSize framebuffer = window_.framebufferSize();
    int width = 0, height = 0;
    glfwGetWindowSize(window_.handle(), &width, &height);
    if (width <= 0 || height <= 0 || framebuffer.width <= 0 || framebuffer.height <= 0) {
        return std::nullopt;
    }
    return FramebufferPoint{cursorX_ * framebuffer.width / width,
                            cursorY_ * framebuffer.height / height,
                            {framebuffer.width, framebuffer.height}};
}

bool InputRouter::panelTakes(const InputEvent& event) {
    // The same rule as the window's callbacks: presses and scrolls over the panel, and keys
    // while a text field has focus, are the panel's; releases always reach the camera.
    switch (event.kind) {
    case InputKind::MouseButton:
        return event.pressed && ImGuiLayer::wantsMouse();
    case InputKind::Scroll:
        return ImGuiLayer::wantsMouse();
    case InputKind::Key:
        return event.pressed && ImGuiLayer::wantsKeyboard();
    default:
        return false;
    }
}

void InputRouter::track(const InputEvent& event) {
    if (event.kind == InputKind::CursorMove) {
        replayedPointer_.x = event.x;
        replayedPointer_.y = event.y;
    } else if (event.kind == InputKind::MouseButton && event.button >= 0 && event.button < 3) {
        replayedPointer_.down[event.button] = event.pressed;
    } else if (event.kind == InputKind::Scroll) {
        replayedPointer_.wheel += event.y;
    }
}

} // namespace shadelab::viewer
