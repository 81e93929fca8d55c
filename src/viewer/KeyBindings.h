#pragma once
// Which key does what (docs/viewer.md lists the same table for people).

#include <optional>
#include <string_view>
#include <variant>

#include "lighting/Material.h"
#include "viewer/CameraController.h"

namespace shadelab::viewer {

struct HoldMove {
    Move move; // held while the key is down
};
struct ChooseModel {
    lighting::ModelId model; // keys 1-8: models() in registry order
};
struct ChooseShading {
    lighting::Shading shading; // F, G, P
};
struct NextScene {};
struct Reload {};
struct Screenshot {};
struct Quit {};
struct TogglePanel {};
struct DeleteSelected {}; // Delete: removes the selected object and what it carries
struct ToggleCurves {};   // B: the selected object's Bezier curve and control polygon

using KeyCommand = std::variant<HoldMove, ChooseModel, ChooseShading, NextScene, Reload, Screenshot,
                                Quit, TogglePanel, DeleteSelected, ToggleCurves>;

// The command bound to a GLFW key code, if any.
std::optional<KeyCommand> commandForKey(int key);

// One line for the panel, e.g. "WASD QE move, drag look, ...".
std::string_view keyHelp();

} // namespace shadelab::viewer
