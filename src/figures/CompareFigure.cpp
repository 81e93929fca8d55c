// SPDX-License-Identifier: MIT
#include "figures/CompareFigure.h"

#include "lighting/Registry.h"
#include "scene/SceneLoader.h"

namespace shadelab::figures {

scene::Scene compareSphereScene() {
    return scene::loadBuiltinScene("compare-sphere"); // scenes/compare-sphere.json
}

static std::string shadingLabel(lighting::Shading s) {
    return std::string(lighting::shadingName(s)) + " shading";
}

static std::vector<std::string> rowNames(const CompareRequest& request) {
    std::vector<std::string> rows;
    if (request.layout == Layout::Landscape) {
        for (const lighting::Shading s : request.shadings) {
            rows.push_back(shadingLabel(s));
        }
    } else {
        for (const lighting::ModelId id : request.models) {
            rows.emplace_back(lighting::model(id).name);
        }
    }
    return rows;
}

GridLayout compareLayout(const CompareRequest& request, const Font& font) {
    const bool landscape = request.layout == Layout::Landscape;
    const double textScale = textScaleFor(request.cell.height);
    GridLayout layout;
    layout.rows = static_cast<int>(landscape ? request.shadings.size() : request.models.size());
    layout.columns = static_cast<int>(landscape ? request.models.size() : request.shadings.size());
    layout.cellWidth = request.cell.width;
    layout.cellHeight = request.cell.height;
    scaleLabelStrips(layout, textScale);
    layout.rowLabelWidth = rowLabelWidthFor(rowNames(request), font, textScale);
    return layout;
}

io::Image renderCompareFigure(scene::Scene& scene, const CompareRequest& request,
                              render::Renderer& renderer, const Font& font) {
    const bool landscape = request.layout == Layout::Landscape;
    const GridLayout layout = compareLayout(request, font);
    GridLabels labels;
    labels.title =
        scene.name + (landscape ? ": shading mode (rows) \u00d7 lighting model (columns)"
                                : ": lighting model (rows) \u00d7 shading mode (columns)");
    labels.rows = rowNames(request);
    if (landscape) {
        for (const lighting::ModelId id : request.models) {
            labels.columns.emplace_back(lighting::model(id).name);
        }
    } else {
        for (const lighting::Shading s : request.shadings) {
            labels.columns.push_back(shadingLabel(s));
        }
    }
    if (themeOverridesBackground(request.theme)) {
        scene.background = glm::vec3(lightThemeBackground);
    }
    const CellMaterials materials(scene);
    std::vector<io::Image> cells;
    for (int r = 0; r < layout.rows; ++r) {
        for (int c = 0; c < layout.columns; ++c) {
            const auto modelIndex = static_cast<std::size_t>(landscape ? c : r);
            const auto shadingIndex = static_cast<std::size_t>(landscape ? r : c);
            const lighting::ModelId id = request.models[modelIndex];
            const lighting::Shading s = request.shadings[shadingIndex];
            materials.prepare(scene, id, s, request.materials);
            cells.push_back(render::renderOffscreen(renderer, scene, request.cell,
                                                    request.timeSeconds, request.samples));
            std::string caption = std::string(lighting::model(id).name) + " \u00b7 " +
                                  std::string(lighting::shadingName(s));
            if (request.parameterLabels && !scene.objects.empty()) {
                caption = describeKeyParameters(id, scene.objects.front().material);
                if (lighting::model(id).preset.ambient && request.materials.preset) {
                    caption += (caption.empty() ? "" : ", ") + std::string("Ia ") +
                               describeColour(scene.lights.ambient());
                }
                if (caption.empty()) {
                    caption = "rd " + describeColour(scene.objects.front().material.rd);
                }
            }
            labels.captions.push_back(caption);
        }
    }
    return composeContactSheet(layout, cells, labels, font,
                               sheetStyle(request.theme, textScaleFor(request.cell.height)));
}

} // namespace shadelab::figures
