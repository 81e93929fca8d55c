#pragma once
// The compare figure: one scene rendered under every chosen lighting model (rows) in every
// chosen shading mode (columns), on one labelled contact sheet.

#include <string>
#include <vector>

#include "figures/Font.h"
#include "figures/GridLayout.h"
#include "io/Image.h"
#include "lighting/Material.h"
#include "render/Renderer.h"
#include "scene/Scene.h"

namespace shadelab::figures {

// The default scene of `shadelab compare`: one sphere, coarse enough (24 x 16) that flat
// facets and Gouraud's smeared highlight are plain to see, lit from the upper left.
scene::Scene compareSphereScene();

struct CompareRequest {
    std::vector<lighting::ModelId> models;   // rows
    std::vector<lighting::Shading> shadings; // columns
    scene::ImageSize cell{240, 180};
    double timeSeconds = 0.0;
};

// The layout the figure will have, for tests and for sizing checks before rendering.
GridLayout compareLayout(const CompareRequest& request, const Font& font);

// Renders every cell (overriding every material's model and shading) and composes the sheet.
io::Image renderCompareFigure(scene::Scene& scene, const CompareRequest& request,
                              render::Renderer& renderer, const Font& font);

} // namespace shadelab::figures
