#include "figures/CompareFigure.h"

#include "figures/ContactSheet.h"
#include "lighting/Registry.h"
#include "scene/SceneLoader.h"

namespace shadelab::figures {

scene::Scene compareSphereScene() {
    return scene::parseScene(R"({
      "format": 1,
      "name": "compare-sphere",
      "background": [0.08, 0.08, 0.09],
      "camera": {"eye": [0, 0, 3.4], "target": [0, 0, 0], "fovY": 42},
      "lights": [{"type": "point", "position": [-3, 3, 4]}],
      "objects": [{"name": "sphere", "mesh": {"type": "sphere", "slices": 24, "stacks": 16},
                   "material": {"ra": 0.1, "rd": [0.385, 0.647, 0.812], "rs": 1, "h": 32},
                   "transform": [{"rotate": {"axis": [1, 0, 0], "degrees": 20}}]}]
    })",
                             "compare-sphere (built in)", ".");
}

static std::vector<std::string> rowNames(const CompareRequest& request) {
    std::vector<std::string> rows;
    for (const lighting::ModelId id : request.models) {
        rows.emplace_back(lighting::model(id).name);
    }
    return rows;
}

GridLayout compareLayout(const CompareRequest& request, const Font& font) {
    GridLayout layout;
    layout.rows = static_cast<int>(request.models.size());
    layout.columns = static_cast<int>(request.shadings.size());
    layout.cellWidth = request.cell.width;
    layout.cellHeight = request.cell.height;
    layout.rowLabelWidth = rowLabelWidthFor(rowNames(request), font);
    return layout;
}

io::Image renderCompareFigure(scene::Scene& scene, const CompareRequest& request,
                              render::Renderer& renderer, const Font& font) {
    const GridLayout layout = compareLayout(request, font);
    GridLabels labels;
    labels.title = scene.name + ": lighting model (rows) \u00d7 shading mode (columns)";
    labels.rows = rowNames(request);
    for (const lighting::Shading s : request.shadings) {
        labels.columns.emplace_back(std::string(lighting::shadingName(s)) + " shading");
    }
    std::vector<io::Image> cells;
    for (const lighting::ModelId id : request.models) {
        for (const lighting::Shading s : request.shadings) {
            scene.overrideModel(id);
            scene.overrideShading(s);
            cells.push_back(
                render::renderOffscreen(renderer, scene, request.cell, request.timeSeconds));
            labels.captions.push_back(std::string(lighting::model(id).name) + " \u00b7 " +
                                      std::string(lighting::shadingName(s)));
        }
    }
    return composeContactSheet(layout, cells, labels, font);
}

} // namespace shadelab::figures
