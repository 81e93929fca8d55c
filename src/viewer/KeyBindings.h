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
struct ToggleCameraMode {};   // O: orbit about the target, or fly
struct SaveScene {};          // Ctrl+S (S alone is a HoldMove)
struct ToggleFlashlight {};   // L: the camera's flashlight on and off (F is flat shading)
struct ToggleSkyAnchor {};    // K: the sky stops following the camera and shows as a cube
struct DeleteSelected {};     // Delete: removes the selected object and what it carries
struct ToggleCurves {};       // B: the selected object's Bezier curve and control polygon
struct ToggleLightMarkers {}; // M: a marker at each point and spot light, to drag it by
struct ToggleShadows {};      // X: shadow maps off and on (render::RendererOptions::shadows)

using KeyCommand =
    std::variant<HoldMove, ChooseModel, ChooseShading, NextScene, Reload, Screenshot, Quit,
                 TogglePanel, ToggleCameraMode, SaveScene, ToggleFlashlight, ToggleSkyAnchor,
                 DeleteSelected, ToggleCurves, ToggleLightMarkers, ToggleShadows>;

// The command bound to a GLFW key code, if any; `control` is whether a Ctrl key is held.
std::optional<KeyCommand> commandForKey(int key, bool control = false);
// Whether `key` is one of the Ctrl keys, which the viewer tracks for Ctrl+S.
bool isControlKey(int key);

// One line for the panel, e.g. "WASD QE move, drag look, ...".
std::string_view keyHelp();

} // namespace shadelab::viewer
