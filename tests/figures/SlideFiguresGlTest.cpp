// SPDX-License-Identifier: MIT
// The figures for slides, through headless EGL: landscape grids, text that grows with the
// cells, presets and material options per cell, the light theme, MSAA, and the sweep.

#include <cstdio>

#include <gtest/gtest.h>

#include "figures/CellMaterials.h"
#include "figures/CompareFigure.h"
#include "figures/MaterialOptions.h"
#include "figures/SweepFigure.h"
#include "lighting/Registry.h"
#include "platform/HeadlessContext.h"
#include "render/Renderer.h"

namespace shadelab::figures {
namespace {

struct Gl {
    platform::HeadlessContext context;
    render::Renderer renderer;
    Font font;
};

Gl& gl() {
    static Gl instance;
    return instance;
}

lighting::ModelId id(const char* name) {
    return *lighting::findModel(name);
}

CompareRequest allModels(scene::ImageSize cell) {
    CompareRequest request;
    for (lighting::ModelId m = 0; m < lighting::models().size(); ++m) {
        request.models.push_back(m);
    }
    request.shadings.assign(std::begin(lighting::allShadings), std::end(lighting::allShadings));
    request.cell = cell;
    return request;
}

TEST(SlideFigures, LandscapePutsTheModelsInColumns) {
    CompareRequest request = allModels({96, 72});
    request.layout = Layout::Landscape;
    const GridLayout layout = compareLayout(request, gl().font);
    EXPECT_EQ(layout.columns, 8);
    EXPECT_EQ(layout.rows, 3);
    scene::Scene scene = compareSphereScene();
    const io::Image sheet = renderCompareFigure(scene, request, gl().renderer, gl().font);
    EXPECT_EQ(sheet.width(), layout.width());
    EXPECT_EQ(sheet.height(), layout.height());
    std::printf("[ measured ] landscape 8 x 3 grid of 96x72 cells: %dx%d\n", sheet.width(),
                sheet.height());
    EXPECT_GT(sheet.width(), 2 * sheet.height()) << "wide enough for a 16:9 slide";
}

TEST(SlideFigures, TextGrowsWithTheCellsAndNeverShrinks) {
    const GridLayout small = compareLayout(allModels({96, 72}), gl().font);
    const GridLayout classic = compareLayout(allModels({240, 180}), gl().font);
    const GridLayout large = compareLayout(allModels({480, 360}), gl().font);
    EXPECT_EQ(small.titleHeight, classic.titleHeight);
    EXPECT_EQ(small.rowLabelWidth, classic.rowLabelWidth);
    EXPECT_EQ(large.titleHeight, 2 * classic.titleHeight);
    EXPECT_EQ(large.captionHeight, 2 * classic.captionHeight);
    EXPECT_NEAR(large.rowLabelWidth, 2 * classic.rowLabelWidth, 2);
}

// Pixels of a cell that are neither the background nor the sphere's one flat colour: with the
// constant model, only anti-aliased edge pixels can be.
int edgeBlends(const io::Image& image, io::Rgba background, io::Rgba fill) {
    int n = 0;
    for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width(); ++x) {
            const io::Rgba p = image.at(x, y);
            n += (p == background || p == fill) ? 0 : 1;
        }
    }
    return n;
}

TEST(SlideFigures, MsaaBlendsTheEdgesAndKeepsTheInterior) {
    scene::Scene scene = compareSphereScene();
    scene.overrideModel(id("constant"));
    const io::Image one = render::renderOffscreen(gl().renderer, scene, {96, 72}, 0.0, 1);
    const io::Image four = render::renderOffscreen(gl().renderer, scene, {96, 72}, 0.0, 4);
    const io::Rgba background = one.at(0, 0), fill = one.at(48, 36);
    const int blendsOne = edgeBlends(one, background, fill);
    const int blendsFour = edgeBlends(four, background, fill);
    std::printf("[ measured ] silhouette pixels between background and fill: %d (1 sample), "
                "%d (4 samples)\n",
                blendsOne, blendsFour);
    EXPECT_EQ(blendsOne, 0) << "one sample: every pixel is in or out";
    EXPECT_GT(blendsFour, 60) << "four samples: the silhouette (~170 pixels) is blended";
    EXPECT_EQ(four.at(48, 36), fill) << "inside, MSAA changes nothing";
    EXPECT_EQ(four.at(0, 0), background);
}

TEST(SlideFigures, EachCellStartsFromTheScenesOwnMaterials) {
    scene::Scene scene = compareSphereScene();
    const CellMaterials cells(scene);
    const MaterialRecipe preset{.preset = true, .edit = {}};
    cells.prepare(scene, id("strauss"), lighting::Shading::Phong, preset);
    EXPECT_EQ(scene.lights.ambient(), glm::vec3(0.2f));
    EXPECT_FLOAT_EQ(scene.materialOf(0).smoothness, 0.8f);
    cells.prepare(scene, id("phong"), lighting::Shading::Flat, preset);
    EXPECT_EQ(scene.lights.ambient(), glm::vec3(1.0f)) << "Strauss's Ia does not leak";
    EXPECT_FLOAT_EQ(scene.materialOf(0).smoothness, 0.5f);
    MaterialRecipe options{.preset = true, .edit = [](lighting::Material& m) { m.rs = {}; }};
    cells.prepare(scene, id("ashikhmin-shirley"), lighting::Shading::Phong, options);
    EXPECT_EQ(scene.materialOf(0).rs, glm::vec3(0.0f)) << "options come after the preset";
}

TEST(SlideFigures, ParameterLabelsNameWhatThePresetSet) {
    lighting::Material m;
    m.model = id("ashikhmin-shirley");
    EXPECT_EQ(describeKeyParameters(m.model, lighting::withPreset(m)), "rs 0.05, nu 10, nv 100");
    m.model = id("cook-torrance");
    EXPECT_EQ(describeKeyParameters(m.model, lighting::withPreset(m)),
              "rs 1, roughness 0.1, f0 0.04, beckmann");
    m.model = id("strauss");
    EXPECT_EQ(describeKeyParameters(m.model, lighting::withPreset(m)), "smoothness 0.8")
        << "metalness and transparency 0 are features left off";
    m.metalness = 0.5f;
    EXPECT_EQ(describeKeyParameters(m.model, m), "smoothness 0.5, metalness 0.5");
}

TEST(SlideFigures, TheLightThemeRendersOnWhite) {
    CompareRequest request;
    request.models = {id("phong")};
    request.shadings = {lighting::Shading::Phong};
    request.cell = {64, 48};
    request.theme = Theme::Light;
    scene::Scene scene = compareSphereScene();
    const io::Image sheet = renderCompareFigure(scene, request, gl().renderer, gl().font);
    const PixelRect cell = compareLayout(request, gl().font).cell(0, 0);
    EXPECT_EQ(sheet.at(cell.x + 1, cell.y + 1), (io::Rgba{255, 255, 255, 255}));
}

// Pixels of the cell at least 240 in every channel: the highlight's area.
int highlightArea(const io::Image& sheet, const PixelRect& cell) {
    int n = 0;
    for (int y = cell.y; y < cell.y + cell.height; ++y) {
        for (int x = cell.x; x < cell.x + cell.width; ++x) {
            const io::Rgba p = sheet.at(x, y);
            n += (p.r >= 240 && p.g >= 240 && p.b >= 240) ? 1 : 0;
        }
    }
    return n;
}

TEST(SlideFigures, TheShininessSweepNarrowsTheHighlight) {
    SweepRequest request;
    request.model = id("phong");
    request.parameter = "h";
    request.values = {"1", "4", "16", "64", "128"};
    for (const std::string& v : request.values) {
        request.edits.push_back(parseParameterEdit("h", v, "--values"));
    }
    request.cell = {120, 90};
    scene::Scene scene = compareSphereScene();
    const io::Image sheet = renderSweepFigure(scene, request, gl().renderer, gl().font);
    const GridLayout layout = sweepLayout(request, gl().font);
    EXPECT_EQ(sheet.width(), layout.width());
    EXPECT_EQ(layout.columns, 5);
    int previous = 1 << 30;
    for (int c = 0; c < 5; ++c) {
        const int area = highlightArea(sheet, layout.cell(0, c));
        std::printf("[ measured ] phong h = %s: highlight %d pixels\n",
                    request.values[static_cast<std::size_t>(c)].c_str(), area);
        EXPECT_LT(area, previous) << "h = " << request.values[static_cast<std::size_t>(c)];
        EXPECT_GT(area, 0);
        previous = area;
    }
}

} // namespace
} // namespace shadelab::figures
