// SPDX-License-Identifier: MIT
#pragma once
// The Dear ImGui panel: scenes, materials, lights, camera, frame times and the last error.
//
// Parameter edits (colours, exponents, light positions) take effect at once: they write the
// scene directly, and the Observer uploads them. A change of model or shading needs a
// program that may not compile (after a reload from disk), so the panel only asks for it, as a
// ViewerCommand, and the viewer tries it through the SceneSession.

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "lighting/Material.h"
#include "platform/Context.h"
#include "platform/Window.h"
#include "render/Renderer.h"
#include "scene/Scene.h"
#include "viewer/CameraController.h"
#include "viewer/FrameStats.h"
#include "viewer/LightEditor.h"
#include "viewer/ViewerCommand.h"

namespace shadelab::viewer {

struct PanelView {
    scene::Scene& scene;
    CameraController& camera;
    const FrameStats& stats;
    const std::vector<std::string>& sceneNames;
    const platform::ContextInfo& context;
    platform::FramebufferSize framebuffer;
    bool diskShaders = false;
    const std::string& error;             // empty when the last change worked
    int selected = -1;                    // the object a left click selected, -1 for none
    LightEditor& lights;                  // the selected light and the markers; moves lights
    double timeSeconds = 0.0;             // where an attached light's object is now
    render::Renderer* renderer = nullptr; // for the Shadows section; none: no section
};

// What the panel asks for this frame, in the order its widgets were used: the same commands
// keys give (viewer/ViewerCommand.h), carried out by Viewer::apply.
using PanelRequests = std::vector<ViewerCommand>;

// Builds the panel for this frame; call between ImGuiLayer::beginFrame() and endFrame().
PanelRequests drawPanel(const PanelView& view);

// The error alone, for when the panel is hidden: an error must never be invisible.
PanelRequests drawErrorOnly(const std::string& error);

} // namespace shadelab::viewer
