#include "viewer/KeyBindings.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "lighting/Registry.h"

namespace shadelab::viewer {

std::optional<KeyCommand> commandForKey(int key) {
    switch (key) {
    case GLFW_KEY_W:
        return HoldMove{Move::Forward};
    case GLFW_KEY_S:
        return HoldMove{Move::Back};
    case GLFW_KEY_A:
        return HoldMove{Move::Left};
    case GLFW_KEY_D:
        return HoldMove{Move::Right};
    case GLFW_KEY_Q:
        return HoldMove{Move::Down};
    case GLFW_KEY_E:
        return HoldMove{Move::Up};
    case GLFW_KEY_F:
        return ChooseShading{lighting::Shading::Flat};
    case GLFW_KEY_G:
        return ChooseShading{lighting::Shading::Gouraud};
    case GLFW_KEY_P:
        return ChooseShading{lighting::Shading::Phong};
    case GLFW_KEY_TAB:
        return NextScene{};
    case GLFW_KEY_R:
        return Reload{};
    case GLFW_KEY_F12:
        return Screenshot{};
    case GLFW_KEY_ESCAPE:
        return Quit{};
    case GLFW_KEY_H:
        return TogglePanel{};
    case GLFW_KEY_DELETE:
        return DeleteSelected{};
    case GLFW_KEY_B:
        return ToggleCurves{};
    default:
        break;
    }
    if (key >= GLFW_KEY_1 && key <= GLFW_KEY_9) {
        const auto index = static_cast<std::size_t>(key - GLFW_KEY_1);
        if (index < lighting::models().size()) {
            return ChooseModel{static_cast<lighting::ModelId>(index)};
        }
    }
    return std::nullopt;
}

std::string_view keyHelp() {
    return "WASD/QE move, drag to look, scroll zooms | 1-8 model, F/G/P shading | "
           "Tab next scene, R reload, F12 screenshot, H panel, Esc quit | click selects, "
           "right-click plants, Del deletes, B curve";
}

} // namespace shadelab::viewer
