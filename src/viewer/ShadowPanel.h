// SPDX-License-Identifier: MIT
#pragma once
// The panel's "Shadows" section: shadows on and off (the X key does the same), which lights
// cast them (at most 4), and the map settings of the scene file's "shadowMaps", live.

#include <vector>

#include "render/Renderer.h"
#include "scene/Scene.h"
#include "viewer/ViewerCommand.h"

namespace shadelab::viewer {

// Nothing without a renderer (a panel drawn for a test). Which lights cast and the map
// settings are asked for as commands (SetLight, SetShadowMaps), so undo sees them.
void shadowsSection(const scene::Scene& scene, render::Renderer* renderer,
                    std::vector<ViewerCommand>& requests);

// The X key: shadow maps off, or on again.
void toggleShadows(render::Renderer& renderer);

} // namespace shadelab::viewer
