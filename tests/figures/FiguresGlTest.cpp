// SPDX-License-Identifier: MIT
// The rendered figures, through headless EGL: the compare grid's geometry and labels, cells
// that differ where the models or modes differ, and every pitfall's mistake against its fix.

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "figures/CompareFigure.h"
#include "figures/ContactSheet.h"
#include "figures/Pitfalls.h"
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

// Mean absolute difference per channel over a rectangle of two images, 0..255.
double meanDifference(const io::Image& a, PixelRect ra, const io::Image& b, PixelRect rb) {
    double total = 0;
    for (int y = 0; y < ra.height; ++y) {
        for (int x = 0; x < ra.width; ++x) {
            const io::Rgba p = a.at(ra.x + x, ra.y + y), q = b.at(rb.x + x, rb.y + y);
            total += std::abs(p.r - q.r) + std::abs(p.g - q.g) + std::abs(p.b - q.b);
        }
    }
    return total / (3.0 * ra.width * ra.height);
}

// Pixels in `box` that differ from `background` by more than a faint anti-aliasing step.
int inkPixels(const io::Image& image, PixelRect box, io::Rgba background) {
    int n = 0;
    for (int y = box.y; y < box.y + box.height; ++y) {
        for (int x = box.x; x < box.x + box.width; ++x) {
            const io::Rgba p = image.at(x, y);
            n += std::abs(p.r - background.r) + std::abs(p.g - background.g) +
                             std::abs(p.b - background.b) >
                         90
                     ? 1
                     : 0;
        }
    }
    return n;
}

class CompareFigureTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        request_ = new CompareRequest;
        request_->models = {id("constant"), id("lambert"), id("phong"), id("ward")};
        request_->shadings = {lighting::Shading::Flat, lighting::Shading::Gouraud,
                              lighting::Shading::Phong};
        request_->cell = {96, 72};
        scene::Scene scene = compareSphereScene();
        sheet_ = new io::Image(renderCompareFigure(scene, *request_, gl().renderer, gl().font));
        layout_ = new GridLayout(compareLayout(*request_, gl().font));
    }
    static void TearDownTestSuite() {
        delete request_;
        delete sheet_;
        delete layout_;
    }
    static double cellDifference(int r1, int c1, int r2, int c2) {
        return meanDifference(*sheet_, layout_->cell(r1, c1), *sheet_, layout_->cell(r2, c2));
    }
    static CompareRequest* request_;
    static io::Image* sheet_;
    static GridLayout* layout_;
};
CompareRequest* CompareFigureTest::request_ = nullptr;
io::Image* CompareFigureTest::sheet_ = nullptr;
GridLayout* CompareFigureTest::layout_ = nullptr;

TEST_F(CompareFigureTest, ImageSizeIsTheLayouts) {
    EXPECT_EQ(sheet_->width(), layout_->width());
    EXPECT_EQ(sheet_->height(), layout_->height());
    EXPECT_EQ(layout_->width(),
              2 * layout_->margin + layout_->rowLabelWidth + 3 * 96 + 2 * layout_->gap);
    EXPECT_EQ(layout_->height(), 2 * layout_->margin + layout_->titleHeight +
                                     layout_->headerHeight + 4 * (72 + layout_->captionHeight) +
                                     3 * layout_->gap);
    // The row labels fit "constant" and "lambert" at least.
    EXPECT_GT(layout_->rowLabelWidth, static_cast<int>(gl().font.width("constant", 15)));
}

TEST_F(CompareFigureTest, EveryRowColumnAndCellIsLabelled) {
    const io::Rgba white{255, 255, 255, 255}, captionGrey{236, 236, 236, 255};
    EXPECT_GT(inkPixels(*sheet_, layout_->title(), white), 100);
    for (int c = 0; c < layout_->columns; ++c) {
        EXPECT_GT(inkPixels(*sheet_, layout_->columnLabel(c), white), 40) << "column " << c;
    }
    for (int r = 0; r < layout_->rows; ++r) {
        EXPECT_GT(inkPixels(*sheet_, layout_->rowLabel(r), white), 40) << "row " << r;
        for (int c = 0; c < layout_->columns; ++c) {
            EXPECT_GT(inkPixels(*sheet_, layout_->caption(r, c), captionGrey), 30)
                << "caption " << r << "," << c;
        }
    }
}

TEST_F(CompareFigureTest, CellsDifferWhereTheModelsOrModesDo) {
    // Rows: constant, lambert, phong, ward. Columns: flat, gouraud, phong.
    EXPECT_GT(cellDifference(0, 2, 1, 2), 5.0) << "constant vs lambert";
    EXPECT_GT(cellDifference(1, 2, 2, 2), 1.0) << "lambert vs phong (the highlight)";
    EXPECT_GT(cellDifference(2, 0, 2, 2), 1.0) << "phong model: flat vs phong shading";
    EXPECT_GT(cellDifference(2, 1, 2, 2), 0.3) << "phong model: gouraud vs phong shading";
    EXPECT_GT(cellDifference(1, 0, 1, 1), 1.0) << "lambert: flat vs gouraud";
    // The constant model ignores normals, so where it is evaluated cannot matter.
    EXPECT_LT(cellDifference(0, 0, 0, 2), 0.01) << "constant: flat vs phong";
    EXPECT_LT(cellDifference(0, 1, 0, 2), 0.01) << "constant: gouraud vs phong";
}

TEST_F(CompareFigureTest, CellsHoldTheRenderersPixels) {
    // The constant model's sphere in the middle of its cell is rd, exactly.
    const PixelRect cell = layout_->cell(0, 2);
    const io::Rgba centre = sheet_->at(cell.x + cell.width / 2, cell.y + cell.height / 2);
    EXPECT_EQ(centre.r, static_cast<int>(std::lround(255 * 0.385)));
    EXPECT_EQ(centre.g, static_cast<int>(std::lround(255 * 0.647)));
    EXPECT_EQ(centre.b, static_cast<int>(std::lround(255 * 0.812)));
}

TEST(PitfallsTest, EveryMistakeVisiblyDiffersFromItsFix) {
    const std::vector<PitfallFigure> figures = renderPitfalls(gl().renderer, gl().font, {160, 112});
    ASSERT_EQ(figures.size(), 14u);
    EXPECT_EQ(gl().renderer.teachingMistakes(), render::TeachingMistakes{});
    char letter = 'a';
    for (const PitfallFigure& f : figures) {
        EXPECT_EQ(f.letter, letter++);
        EXPECT_FALSE(f.caption.empty());
        EXPECT_EQ(f.slug.front(), f.letter);
        const PitfallPanel* mistake = nullptr;
        const PitfallPanel* fix = nullptr;
        for (const PitfallPanel& p : f.panels) {
            mistake = p.role == PanelRole::Mistake ? &p : mistake;
            fix = p.role == PanelRole::Fix ? &p : fix;
        }
        ASSERT_TRUE(mistake && fix) << f.slug;
        // A visible difference: a good share of the pixels change by more than an eighth of
        // the range in some channel (backgrounds dilute a plain mean).
        int changed = 0;
        for (int y = 0; y < 112; ++y) {
            for (int x = 0; x < 160; ++x) {
                const io::Rgba p = mistake->image.at(x, y), q = fix->image.at(x, y);
                changed +=
                    std::max({std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b)}) > 32
                        ? 1
                        : 0;
            }
        }
        const double share = changed / (160.0 * 112.0);
        std::printf("[ pitfall ] %s: %.1f%% of the pixels differ visibly\n", f.slug.c_str(),
                    100 * share);
        EXPECT_GT(share, 0.01) << f.slug;
        // The labelled figure holds all panels side by side, with room for the labels.
        EXPECT_GT(f.figure.width(), static_cast<int>(f.panels.size()) * 160);
        EXPECT_GT(f.figure.height(), 112 + 40);
    }
}

TEST(PitfallsTest, MistakesAreOffAgainForOrdinaryRenders) {
    // After the pitfalls, the same renderer draws the compare sphere exactly as a fresh one.
    renderPitfalls(gl().renderer, gl().font, {64, 48});
    scene::Scene a = compareSphereScene(), b = compareSphereScene();
    const io::Image used = render::renderOffscreen(gl().renderer, a, {64, 48});
    render::Renderer fresh;
    const io::Image clean = render::renderOffscreen(fresh, b, {64, 48});
    EXPECT_EQ(used.bytes(), clean.bytes());
}

} // namespace
} // namespace shadelab::figures
