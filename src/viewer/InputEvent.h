// SPDX-License-Identifier: MIT
#pragma once
// One input event, the same whether it came from the window (GLFW callbacks) or from an
// --input replay file, so a replay drives exactly the code a person drives.

#include <optional>
#include <string>
#include <string_view>

namespace shadelab::viewer {

enum class InputKind { Key, MouseButton, CursorMove, Scroll, Resize };

struct InputEvent {
    InputKind kind = InputKind::Key;
    int key = 0;          // Key: a GLFW key code (GLFW_KEY_W, ...)
    int button = 0;       // MouseButton: a GLFW mouse button (0 = left)
    bool pressed = false; // Key, MouseButton: down (true) or up
    double x = 0.0;       // CursorMove: window coordinates; Scroll: unused; Resize: width
    double y = 0.0;       // CursorMove: window coordinates; Scroll: offset; Resize: height
};

// "W", "1", "TAB", "ESCAPE", "F12", ... (case-insensitive) -> GLFW key code.
std::optional<int> keyFromName(std::string_view name);
// The names keyFromName accepts, for error messages.
std::string keyNameList();

} // namespace shadelab::viewer
