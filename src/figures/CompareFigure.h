// SPDX-License-Identifier: MIT
#pragma once
// The compare figure: one scene rendered under every chosen lighting model in every chosen
// shading mode, on one labelled contact sheet. Portrait puts the models in rows and the
// shading modes in columns; landscape turns it round, for 16:9 slides.

#include <memory>
#include <string>
#include <vector>

#include "figures/CellMaterials.h"
#include "figures/ContactSheet.h"
#include "figures/Font.h"
#include "figures/GridLayout.h"
#include "io/Image.h"
#include "lighting/Material.h"
#include "lighting/ModelFile.h"
#include "lighting/Terms.h"
#include "render/Renderer.h"
#include "scene/Scene.h"

namespace shadelab::figures {

// The default scene of `shadelab compare`: one sphere, coarse enough (24 x 16) that flat
// facets and Gouraud's smeared highlight are plain to see, lit from the upper left. It is the
// built-in scene compare-sphere, so render, view and compare can name it too.
scene::Scene compareSphereScene();

enum class Layout { Portrait, Landscape };

struct CompareRequest {
    std::vector<lighting::ModelId> models;
    // Empty, or one per entry of `models`: a non-null entry draws that model file instead (a
    // student's model beside the lecture's, docs/model-files.md), its row named by the file.
    std::vector<std::shared_ptr<const lighting::ModelFile>> modelFiles;
    std::vector<lighting::Shading> shadings;
    scene::ImageSize cell{240, 180};
    double timeSeconds = 0.0;
    Layout layout = Layout::Portrait;
    MaterialRecipe materials;     // --preset and the material options
    bool parameterLabels = false; // --labels params: each caption lists the cell's parameters
    Theme theme = Theme::Dark;
    int samples = 4; // MSAA; 1 gives exactly the renderer's single-sample pixels
    lighting::Term term = lighting::Term::All; // --term: every cell shows that part of C
};

// The layout the figure will have, for tests and for sizing checks before rendering.
GridLayout compareLayout(const CompareRequest& request, const Font& font);

// Renders every cell (overriding every material's model and shading) and composes the sheet.
// The scene's materials and ambient are as they were afterwards only up to the last cell's.
io::Image renderCompareFigure(scene::Scene& scene, const CompareRequest& request,
                              render::Renderer& renderer, const Font& font);

} // namespace shadelab::figures
