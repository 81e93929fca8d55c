// SPDX-License-Identifier: MIT
#include "figures/SweepFigure.h"

#include <stdexcept>

#include "lighting/Registry.h"

namespace shadelab::figures {

static std::vector<std::string> rowNames(const SweepRequest& request) {
    return {std::string(lighting::model(request.model).name)};
}

GridLayout sweepLayout(const SweepRequest& request, const Font& font) {
    const double textScale = textScaleFor(request.cell.height);
    GridLayout layout;
    layout.rows = 1;
    layout.columns = static_cast<int>(request.values.size());
    layout.cellWidth = request.cell.width;
    layout.cellHeight = request.cell.height;
    layout.captionHeight = 0; // the column labels name each value; nothing else to say
    scaleLabelStrips(layout, textScale);
    layout.rowLabelWidth = rowLabelWidthFor(rowNames(request), font, textScale);
    return layout;
}

io::Image renderSweepFigure(scene::Scene& scene, const SweepRequest& request,
                            render::Renderer& renderer, const Font& font) {
    if (request.values.size() != request.edits.size() || request.values.empty()) {
        throw std::logic_error("renderSweepFigure: one edit per value, and at least one");
    }
    const GridLayout layout = sweepLayout(request, font);
    GridLabels labels;
    labels.title = std::string(lighting::model(request.model).name) + ", " +
                   std::string(lighting::shadingName(request.shading)) +
                   " shading: " + request.parameter + " from " + request.values.front() + " to " +
                   request.values.back();
    labels.rows = rowNames(request);
    if (themeOverridesBackground(request.theme)) {
        scene.background = glm::vec3(lightThemeBackground);
    }
    const CellMaterials materials(scene);
    std::vector<io::Image> cells;
    for (std::size_t i = 0; i < request.values.size(); ++i) {
        MaterialRecipe recipe = request.materials;
        const MaterialEdit options = recipe.edit, value = request.edits[i];
        // The swept value comes last, so no other option can override it.
        recipe.edit = [options, value](lighting::Material& m) {
            if (options) {
                options(m);
            }
            value(m);
        };
        materials.prepare(scene, request.model, request.shading, recipe);
        cells.push_back(render::renderOffscreen(renderer, scene, request.cell, request.timeSeconds,
                                                request.samples));
        labels.columns.push_back(request.parameter + " = " + request.values[i]);
        labels.captions.emplace_back();
    }
    return composeContactSheet(layout, cells, labels, font,
                               sheetStyle(request.theme, textScaleFor(request.cell.height)));
}

} // namespace shadelab::figures
