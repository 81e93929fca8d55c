// SPDX-License-Identifier: MIT
#pragma once
// The sweep figure: one model, one parameter, one row of spheres, one value each; the
// lecture's shininess slide, rendered (shadelab sweep --model phong --param h --values 1,4,16).

#include <string>
#include <vector>

#include "figures/CellMaterials.h"
#include "figures/ContactSheet.h"
#include "figures/Font.h"
#include "figures/GridLayout.h"
#include "io/Image.h"
#include "render/Renderer.h"
#include "scene/Scene.h"

namespace shadelab::figures {

struct SweepRequest {
    lighting::ModelId model = 2;
    lighting::Shading shading = lighting::Shading::Phong;
    std::string parameter;           // a scene-file key, e.g. "h"
    std::vector<std::string> values; // as written, each already checked: the column labels
    std::vector<MaterialEdit> edits; // one per value, setting `parameter`
    MaterialRecipe materials;        // --preset and other material options, before the value
    scene::ImageSize cell{240, 180};
    double timeSeconds = 0.0;
    Theme theme = Theme::Dark;
    int samples = 4;
};

GridLayout sweepLayout(const SweepRequest& request, const Font& font);

io::Image renderSweepFigure(scene::Scene& scene, const SweepRequest& request,
                            render::Renderer& renderer, const Font& font);

} // namespace shadelab::figures
