#pragma once
// The panel's "Shadows" section: shadows on and off (the X key does the same), which lights
// cast them (at most 4), and the map settings of the scene file's "shadowMaps", live.

#include "render/Renderer.h"
#include "scene/Scene.h"

namespace shadelab::viewer {

// Nothing without a renderer (a panel drawn for a test).
void shadowsSection(scene::Scene& scene, render::Renderer* renderer);

// The X key: shadow maps off, or on again.
void toggleShadows(render::Renderer& renderer);

} // namespace shadelab::viewer
