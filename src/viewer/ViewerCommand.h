// SPDX-License-Identifier: MIT
#pragma once
// Everything a person can ask of the viewer, as one type. Keys (KeyBindings), the panel
// (ViewerPanel), the mouse (InputRouter) and replayed input all produce ViewerCommands, and
// Viewer::apply() carries every one out in one place (ViewerCommands.cpp). A new command is
// one struct here, one branch there, and a binding or a button that produces it.

#include <cstddef>
#include <string>
#include <variant>

#include "lighting/Material.h"
#include "scene/Scene.h"
#include "viewer/CameraController.h"

namespace shadelab::viewer {

// -- the camera ---------------------------------------------------------------------------------
struct HoldMove {
    Move move;        // W/A/S/D/Q/E
    bool held = true; // key down (true) or up
};
struct Look {
    double dx = 0.0, dy = 0.0; // a drag, in screen coordinates
};
struct Pan {
    double dx = 0.0, dy = 0.0; // a middle drag
};
struct Zoom {
    double notches = 0.0; // the wheel
};
struct ToggleCameraMode {}; // O: orbit about the target, or fly
struct ResetCamera {};      // the panel: back to the scene's own camera

// -- what every material shows -------------------------------------------------------------------
struct ChooseModel {
    lighting::ModelId model; // keys 1-8: models() in registry order, with the model's preset
};
struct ChooseShading {
    lighting::Shading shading; // F, G, P
};
// One object's material from the panel (a new shading), tried through the session.
struct SetMaterial {
    std::size_t object = 0;
    lighting::Material material;
};
// A material of the scene's table from the panel (a named one): every object that holds it
// changes, where SetMaterial gives one object a material of its own.
struct SetSharedMaterial {
    scene::MaterialId material = scene::defaultMaterial;
    lighting::Material value;
};
// One object's model from the panel's combo, with the model's preset as keys 1-8 give it.
struct SetObjectModel {
    std::size_t object = 0;
    lighting::ModelId model = 0;
};

// -- scenes and files
// ------------------------------------------------------------------------------
struct NextScene {}; // Tab
struct LoadScene {
    std::string name; // a built-in's name or a file, from the panel
};
struct Reload {};     // F5 or Ctrl+R: the scene file and the shaders from disk
struct SaveScene {};  // Ctrl+S (S alone is a HoldMove)
struct Screenshot {}; // F12

// -- the scene under the mouse -------------------------------------------------------------------
// A pixel of the framebuffer: (0, 0) the top left. The router has already mapped the cursor
// from screen coordinates (they differ on a HiDPI screen).
struct FramebufferPoint {
    double x = 0.0, y = 0.0;
    scene::ImageSize size;
};
struct Click {
    bool left = true; // left selects, right plants
    FramebufferPoint at;
};
struct GrabLight {
    FramebufferPoint at; // a left press on a marker takes hold of its light
};
struct DragLight {
    FramebufferPoint at;
};
struct ReleaseLight {};
struct DeleteSelected {};     // Delete: removes the selected object and what it carries
struct ToggleCurves {};       // B: the selected object's Bezier curve and control polygon
struct ToggleLightMarkers {}; // M: a marker at each point and spot light, to drag it by

// -- edits that the panel makes, and the history (docs/viewer.md, Undo) ------------------------
struct SetLight {
    std::size_t light = 0;
    scene::Light value; // colour, attenuation, castsShadows: as it is to be
};
struct MoveLight {
    std::size_t light = 0;
    glm::vec3 position{0.0f}; // world space; an attached light keeps riding its object
};
struct TurnLight {
    std::size_t light = 0;
    glm::vec3 direction{0.0f, -1.0f, 0.0f}; // world space, not zero
};
struct SetAmbient {
    glm::vec3 ambient{1.0f};
};
struct SetShadowMaps {
    scene::ShadowMaps maps;
};
// The panel's environment light (its switch and intensity); the I key toggles it.
struct SetEnvironmentLight {
    scene::EnvironmentLight light;
};
struct ToggleEnvironmentLight {}; // I: the sky's light on and off; a sky without one gets one
struct Undo {};                   // Ctrl+Z
struct Redo {};                   // Ctrl+Shift+Z, Ctrl+Y

// -- the object gizmo (ObjectGizmo) ----------------------------------------------------------
enum class GizmoMode { Hidden, Translate, Rotate, Scale };
struct ChooseGizmo {
    GizmoMode mode = GizmoMode::Translate; // T, then R or S; the same key again hides it
};
struct GrabGizmo {
    FramebufferPoint at; // a left press on a handle takes hold of it
};
struct DragGizmo {
    FramebufferPoint at;
    bool snap = false; // Shift held: steps of 0.25, 15 degrees, 0.1
};
struct ReleaseGizmo {};

// -- the window ---------------------------------------------------------------------------------
struct ToggleFlashlight {};  // L: the camera's flashlight on and off (F is flat shading)
struct ToggleSkyAnchor {};   // K: the sky stops following the camera and shows as a cube
struct ToggleShadows {};     // X: shadow maps off and on (render::RendererOptions::shadows)
struct ToggleSurfaceMaps {}; // N: materials' maps off and on (RendererOptions::surfaceMaps)
struct CycleTerm {};         // U: the next term view (docs/lighting.md, "Term views")
struct ChooseTerm {          // the panel's term menu
    lighting::Term term = lighting::Term::All;
};
struct TogglePanel {};  // H
struct DismissError {}; // the panel's "dismiss"
struct ResizeWindow {
    int width = 0, height = 0; // screen coordinates, from a replay
};
struct Quit {}; // Esc

using ViewerCommand =
    std::variant<HoldMove, Look, Pan, Zoom, ToggleCameraMode, ResetCamera, ChooseModel,
                 ChooseShading, SetMaterial, SetSharedMaterial, SetObjectModel, NextScene,
                 LoadScene, Reload, SaveScene, Screenshot, Click, GrabLight, DragLight,
                 ReleaseLight, DeleteSelected, ToggleCurves, ToggleLightMarkers, ToggleFlashlight,
                 ToggleSkyAnchor, ToggleShadows, ToggleSurfaceMaps, CycleTerm, ChooseTerm,
                 TogglePanel, DismissError, ResizeWindow, Quit, SetLight, MoveLight, TurnLight,
                 SetAmbient, SetShadowMaps, SetEnvironmentLight, ToggleEnvironmentLight, Undo, Redo,
                 ChooseGizmo, GrabGizmo, DragGizmo, ReleaseGizmo>;

} // namespace shadelab::viewer
