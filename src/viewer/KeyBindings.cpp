#include "viewer/KeyBindings.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "lighting/Registry.h"

namespace shadelab::viewer {

bool isControlKey(int key) {
    return key == GLFW_KEY_LEFT_CONTROL || key == GLFW_KEY_RIGHT_CONTROL;
}

std::optional<KeyCommand> commandForKey(int key, bool control) {
    if (control) {
        // With Ctrl held only Ctrl+S means anything; Ctrl+W must not also fly forward.
        return key == GLFW_KEY_S ? std::optional<KeyCommand>(SaveScene{}) : std::nullopt;
    }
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
    case GLFW_KEY_O:
        return ToggleCameraMode{};
    case GLFW_KEY_L:
        return ToggleFlashlight{};
    case GLFW_KEY_K:
        return ToggleSkyAnchor{};
    case GLFW_KEY_DELETE:
        return DeleteSelected{};
    case GLFW_KEY_B:
        return ToggleCurves{};
    case GLFW_KEY_M:
        return ToggleLightMarkers{};
    case GLFW_KEY_X:
        return ToggleShadows{};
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
    return "WASD/QE move, drag to look, scroll zooms, middle-drag pans, O orbit/fly | 1-8 model "
           "(preset), F/G/P shading | L flashlight, K pin the sky, X shadows | Tab next scene, R "
           "reload, "
           "F12 screenshot, Ctrl+S save scene, H panel, Esc quit | click selects, right-click "
           "plants, Del deletes, B curve | M light markers: drag one to move its light";
}

} // namespace shadelab::viewer
