// SPDX-License-Identifier: MIT
#include "figures/CompareFigure.h"

#include <filesystem>

#include "lighting/Registry.h"
#include "scene/SceneLoader.h"

namespace shadelab::figures {

scene::Scene compareSphereScene() {
    return scene::loadBuiltinScene("compare-sphere"); // scenes/compare-sphere.json
}

static std::string shadingLabel(lighting::Shading s) {
    return std::string(lighting::shadingName(s)) + " shading";
}

// Row `i`'s model: a model file (null for a built-in) and its label, the file's own name.
static const std::shared_ptr<const lighting::ModelFile>& fileOf(const CompareRequest& request,
                                                                std::size_t i) {
    static const std::shared_ptr<const lighting::ModelFile> none;
    return i < request.modelFiles.size() ? request.modelFiles[i] : none;
}

static std::string modelLabel(const CompareRequest& request, std::size_t i) {
    if (const auto& file = fileOf(request, i)) {
        return std::filesystem::path(file->fileName).filename().string();
    }
    return std::string(lighting::model(request.models[i]).name);
}

static std::vector<std::string> rowNames(const CompareRequest& request) {
    std::vector<std::string> rows;
    if (request.layout == Layout::Landscape) {
        for (const lighting::Shading s : request.shadings) {
            rows.push_back(shadingLabel(s));
        }
    } else {
        for (std::size_t i = 0; i < request.models.size(); ++i) {
            rows.emplace_back(modelLabel(request, i));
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
    labels.title = scene.name +
                   (landscape ? ": shading mode (rows) \u00d7 lighting model (columns)"
                              : ": lighting model (rows) \u00d7 shading mode (columns)") +
                   (request.materials.preset ? ", each model's preset" : ", raw defaults") +
                   (request.term == lighting::Term::All
                        ? std::string()
                        : ", " + std::string(lighting::termName(request.term)) + " term only");
    labels.rows = rowNames(request);
    if (landscape) {
        for (std::size_t i = 0; i < request.models.size(); ++i) {
            labels.columns.emplace_back(modelLabel(request, i));
        }
    } else {
        for (const lighting::Shading s : request.shadings) {
            labels.columns.push_back(shadingLabel(s));
        }
    }
    if (themeOverridesBackground(request.theme)) {
        scene.background = glm::vec3(lightThemeBackground);
    }
    scene.term = request.term;
    const CellMaterials materials(scene);
    std::vector<io::Image> cells;
    for (int r = 0; r < layout.rows; ++r) {
        for (int c = 0; c < layout.columns; ++c) {
            const auto modelIndex = static_cast<std::size_t>(landscape ? c : r);
            const auto shadingIndex = static_cast<std::size_t>(landscape ? r : c);
            const lighting::ModelId id = request.models[modelIndex];
            const lighting::Shading s = request.shadings[shadingIndex];
            const auto& file = fileOf(request, modelIndex);
            materials.prepare(scene, id, s, request.materials, file);
            cells.push_back(render::renderOffscreen(renderer, scene, request.cell,
                                                    request.timeSeconds, request.samples));
            std::string caption = modelLabel(request, modelIndex) + " \u00b7 " +
                                  std::string(lighting::shadingName(s));
            if (request.parameterLabels && !scene.objects.empty() && !file) {
                caption = describeKeyParameters(id, scene.materialOf(0));
                if (lighting::model(id).preset.ambient && request.materials.preset) {
                    caption += (caption.empty() ? "" : ", ") + std::string("Ia ") +
                               describeColour(scene.lights.ambient());
                }
                if (caption.empty()) {
                    caption = "rd " + describeColour(scene.materialOf(0).rd);
                }
            }
            labels.captions.push_back(caption);
        }
    }
    return composeContactSheet(layout, cells, labels, font,
                               sheetStyle(request.theme, textScaleFor(request.cell.height)));
}

} // namespace shadelab::figures
