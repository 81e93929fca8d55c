// SPDX-License-Identifier: MIT
#include "viewer/InputEvent.h"

#include <cctype>
#include <utility>
#include <vector>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace shadelab::viewer {

namespace {

const std::vector<std::pair<std::string_view, int>>& namedKeys() {
    static const std::vector<std::pair<std::string_view, int>> keys{
        {"TAB", GLFW_KEY_TAB},
        {"ESCAPE", GLFW_KEY_ESCAPE},
        {"ESC", GLFW_KEY_ESCAPE},
        {"SPACE", GLFW_KEY_SPACE},
        {"ENTER", GLFW_KEY_ENTER},
        {"LEFT_SHIFT", GLFW_KEY_LEFT_SHIFT},
        {"LEFT_CONTROL", GLFW_KEY_LEFT_CONTROL},
        {"RIGHT_CONTROL", GLFW_KEY_RIGHT_CONTROL},
        {"CTRL", GLFW_KEY_LEFT_CONTROL},
        {"DELETE", GLFW_KEY_DELETE},
        {"DEL", GLFW_KEY_DELETE},
    };
    return keys;
}

} // namespace

std::optional<int> keyFromName(std::string_view name) {
    std::string upper;
    for (char c : name) {
        upper += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    }
    if (upper.size() == 1 && upper[0] >= 'A' && upper[0] <= 'Z') {
        return GLFW_KEY_A + (upper[0] - 'A');
    }
    if (upper.size() == 1 && upper[0] >= '0' && upper[0] <= '9') {
        return GLFW_KEY_0 + (upper[0] - '0');
    }
    if (upper.size() >= 2 && upper[0] == 'F') {
        const std::string digits = upper.substr(1);
        if (digits.find_first_not_of("0123456789") == std::string::npos && digits.size() <= 2) {
            const int n = std::stoi(digits);
            if (n >= 1 && n <= 12) {
                return GLFW_KEY_F1 + (n - 1);
            }
        }
    }
    for (const auto& [keyName, code] : namedKeys()) {
        if (upper == keyName) {
            return code;
        }
    }
    return std::nullopt;
}

std::string keyNameList() {
    std::string list = "A-Z, 0-9, F1-F12";
    for (const auto& [keyName, code] : namedKeys()) {
        list += ", " + std::string(keyName);
    }
    return list;
}

} // namespace shadelab::viewer
