// SPDX-License-Identifier: MIT
#pragma once
// The panel's sections that have files of their own (ViewerPanel.cpp draws them in order):
// the selected object and every object's material (MaterialPanel.cpp), and the lights
// (LightPanel.cpp). Each draws with Dear ImGui between ImGuiLayer::beginFrame and endFrame.

#include <cstddef>
#include <string>

#include <imgui.h>

#include "viewer/ViewerPanel.h"

namespace shadelab::viewer {

// Colours are linear and may exceed 1 (a light's Li, an HDR rd).
inline constexpr ImGuiColorEditFlags hdrColor = ImGuiColorEditFlags_Float | ImGuiColorEditFlags_HDR;

// "east (sphere 48x31)", or "object 3 (group)" for one without a name.
std::string objectLabel(const scene::Object& object, std::size_t i);
// What a left click selected: its name and, for a drawn object, its material.
void selectionSection(const PanelView& view, PanelRequests& requests);
// Every object's material: model, shading and the parameters its model reads.
void materialsSection(const PanelView& view, PanelRequests& requests);
// The ambient light, the markers, and each light's place, direction, colour and cone.
void lightsSection(const PanelView& view, PanelRequests& requests);

} // namespace shadelab::viewer
