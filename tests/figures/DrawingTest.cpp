// SPDX-License-Identifier: MIT
// Figure building blocks that need no GL context: layout arithmetic, text, the two back ends,
// the plots' contents, and the material options.

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numeric>

#include <gtest/gtest.h>

#include "XmlCheck.h"
#include "cli/Arguments.h"
#include "figures/CommandSupport.h"
#include "figures/Font.h"
#include "figures/GridLayout.h"
#include "figures/IndexHtml.h"
#include "figures/LobePlot.h"
#include "figures/MaterialOptions.h"
#include "figures/Raster.h"
#include "figures/ShininessPlot.h"
#include "figures/SvgWriter.h"
#include "lighting/Registry.h"

namespace shadelab::figures {
namespace {

const Font& font() {
    static const Font f;
    return f;
}

// xmllint is an independent second opinion where it is installed (libxml2-utils).
void expectXmllintAccepts(const std::string& xml, const char* name) {
    if (std::system("command -v xmllint > /dev/null 2>&1") != 0) {
        return;
    }
    const auto file =
        std::filesystem::temp_directory_path() / (std::string("shadelab-figures-") + name + ".xml");
    std::ofstream(file) << xml;
    EXPECT_EQ(std::system(("xmllint --noout '" + file.string() + "'").c_str()), 0) << name;
    std::filesystem::remove(file);
}

int countOf(const std::string& text, const std::string& what) {
    int n = 0;
    for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) {
        ++n;
    }
    return n;
}

TEST(GridLayout, SizeIsMarginsLabelsCellsAndGaps) {
    GridLayout g;
    g.rows = 8;
    g.columns = 3;
    g.cellWidth = 160;
    g.cellHeight = 120;
    g.rowLabelWidth = 130;
    EXPECT_EQ(g.width(), 2 * g.margin + 130 + 3 * 160 + 2 * g.gap);
    EXPECT_EQ(g.height(), 2 * g.margin + g.titleHeight + g.headerHeight +
                              8 * (120 + g.captionHeight) + 7 * g.gap);
    // The last cell ends one margin before the right edge; the last caption one before the bottom.
    const PixelRect last = g.cell(7, 2);
    EXPECT_EQ(last.x + last.width + g.margin, g.width());
    const PixelRect lastCaption = g.caption(7, 2);
    EXPECT_EQ(lastCaption.y + lastCaption.height + g.margin, g.height());
    EXPECT_EQ(lastCaption.y, last.y + last.height);
}

TEST(GridLayout, CellsAndLabelsDoNotOverlap) {
    GridLayout g;
    g.rows = 3;
    g.columns = 4;
    auto overlap = [](PixelRect a, PixelRect b) {
        return a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height &&
               b.y < a.y + a.height;
    };
    std::vector<PixelRect> boxes{g.title()};
    for (int c = 0; c < g.columns; ++c) {
        boxes.push_back(g.columnLabel(c));
    }
    for (int r = 0; r < g.rows; ++r) {
        boxes.push_back(g.rowLabel(r));
        for (int c = 0; c < g.columns; ++c) {
            boxes.push_back(g.cell(r, c));
            boxes.push_back(g.caption(r, c));
        }
    }
    for (std::size_t i = 0; i < boxes.size(); ++i) {
        EXPECT_GE(boxes[i].x, 0);
        EXPECT_LE(boxes[i].x + boxes[i].width, g.width());
        EXPECT_LE(boxes[i].y + boxes[i].height, g.height());
        for (std::size_t j = i + 1; j < boxes.size(); ++j) {
            EXPECT_FALSE(overlap(boxes[i], boxes[j])) << i << " and " << j;
        }
    }
}

TEST(Font, MeasuresDrawsAndWraps) {
    EXPECT_GT(font().width("shadelab", 14), 40.0);
    EXPECT_NEAR(font().width("ab", 28), 2 * font().width("ab", 14), 0.5);
    EXPECT_GT(font().ascent(20), 10.0);
    io::Image image(120, 30, io::Rgba{255, 255, 255, 255});
    font().draw(image, "Phong \u03b8", 4, 20, 16, {0, 0, 0});
    int dark = 0;
    for (int y = 0; y < 30; ++y) {
        for (int x = 0; x < 120; ++x) {
            dark += image.at(x, y).r < 128 ? 1 : 0;
        }
    }
    EXPECT_GT(dark, 40);
    const auto lines = font().wrap("one two three four five six seven", 12, 60);
    EXPECT_GT(lines.size(), 2u);
    for (const std::string& line : lines) {
        EXPECT_LE(font().width(line, 12), 60.0) << line;
    }
}

TEST(Font, MissingFileIsAClearError) {
    try {
        const Font missing("/nonexistent/font.ttf");
        FAIL() << "no error for a missing font";
    } catch (const FontError& e) {
        EXPECT_NE(std::string(e.what()).find("fonts-dejavu-core"), std::string::npos) << e.what();
    }
}

TEST(Drawing, DashesCoverAboutHalfOfALine) {
    const auto dashes = dashed(Polyline{{{0, 0}, {100, 0}}, {}, 1}, 5, 5);
    EXPECT_EQ(dashes.size(), 10u);
    double drawn = 0;
    for (const Polyline& d : dashes) {
        drawn += d.points.back().x - d.points.front().x;
    }
    EXPECT_NEAR(drawn, 50.0, 1e-9);
}

TEST(Raster, StrokesAreAntiAliased) {
    io::Image image(40, 40, io::Rgba{255, 255, 255, 255});
    strokePolyline(image, Polyline{{{5, 5}, {35, 20}}, {0, 0, 0}, 1.5});
    int black = 0, grey = 0;
    for (int y = 0; y < 40; ++y) {
        for (int x = 0; x < 40; ++x) {
            const int v = image.at(x, y).r;
            black += v < 30 ? 1 : 0;
            grey += v >= 30 && v < 230 ? 1 : 0;
        }
    }
    EXPECT_GT(black, 10);
    EXPECT_GT(grey, 10); // partial coverage at the edges
}

TEST(Svg, EscapesAndIsWellFormed) {
    Drawing d;
    d.width = 100;
    d.height = 50;
    d.add(Text{{10, 20}, "a < b & \"c\" > 'd'", 12, {}, Anchor::Start});
    d.add(Polyline{{{0, 0}, {10, 10}}, {1, 2, 3}, 1});
    d.add(FilledRect{1, 2, 3, 4, {255, 0, 0}});
    const std::string svg = toSvg(d);
    EXPECT_EQ(testing::xmlProblem(svg), "");
    EXPECT_NE(svg.find("a &lt; b &amp; &quot;c&quot; &gt; &#39;d&#39;"), std::string::npos);
    EXPECT_NE(testing::xmlProblem("<svg><text>a < b</text></svg>"), "");
    EXPECT_NE(testing::xmlProblem("<svg><g></svg>"), "");
    EXPECT_NE(testing::xmlProblem("<svg x=1/>"), "");
}

TEST(ShininessPlot, OneCurveAndOneLegendEntryPerExponent) {
    const std::string svg = toSvg(shininessPlot(defaultExponents));
    EXPECT_EQ(testing::xmlProblem(svg), "");
    expectXmllintAccepts(svg, "shininess");
    for (const double h : defaultExponents) {
        EXPECT_NE(svg.find(">h = " + std::to_string(static_cast<int>(h)) + "</text>"),
                  std::string::npos)
            << h;
    }
    // Curves have 361 points; every curve colour appears on a 361-point polyline.
    int curves = 0;
    for (auto at = svg.find("<polyline"); at != std::string::npos;
         at = svg.find("<polyline", at + 1)) {
        const std::string line = svg.substr(at, svg.find('\n', at) - at);
        curves += countOf(line, ",") == 361 ? 1 : 0;
    }
    EXPECT_EQ(curves, 8);
    for (const char* label : {"\u221290\u00b0", "0\u00b0", "90\u00b0", "0.5", "cos(\u03b8)^h"}) {
        EXPECT_NE(svg.find(std::string(">") + label + "<"), std::string::npos) << label;
    }
}

TEST(ShininessPlot, PeaksAtZeroAndNarrowsWithH) {
    // Above half height (y < 226 in the plot's pixels, x < 590 leaves out the legend) the
    // h = 1 curve spans +-60 degrees of the 520-pixel axis, the h = 128 curve +-5.9 degrees,
    // and both are centred on 0 degrees at x = 330.
    const io::Image png = rasterise(shininessPlot({1, 128}), font());
    auto columnsOf = [&](Color c) {
        std::vector<int> xs;
        for (int y = 62; y < 226; ++y) {
            for (int x = 70; x < 590; ++x) {
                const io::Rgba p = png.at(x, y);
                if (std::abs(p.r - c.r) + std::abs(p.g - c.g) + std::abs(p.b - c.b) < 20) {
                    xs.push_back(x);
                }
            }
        }
        return xs;
    };
    const std::vector<int> wide = columnsOf(curveColor(0)), narrow = columnsOf(curveColor(1));
    ASSERT_FALSE(wide.empty());
    ASSERT_FALSE(narrow.empty());
    auto spread = [](const std::vector<int>& xs) {
        return *std::max_element(xs.begin(), xs.end()) - *std::min_element(xs.begin(), xs.end());
    };
    EXPECT_NEAR(spread(wide), 2 * 60.0 / 180 * 520, 8);
    EXPECT_NEAR(spread(narrow), 2 * 5.9 / 180 * 520, 8);
    auto middle = [](const std::vector<int>& xs) {
        return (*std::max_element(xs.begin(), xs.end()) + *std::min_element(xs.begin(), xs.end())) /
               2.0;
    };
    EXPECT_NEAR(middle(wide), 330, 2);
    EXPECT_NEAR(middle(narrow), 330, 2);
}

lighting::ModelId id(const char* name) {
    return *lighting::findModel(name);
}

int peakSample(const std::vector<double>& lobe) {
    return static_cast<int>(std::max_element(lobe.begin(), lobe.end()) - lobe.begin());
}

TEST(LobePlot, PhongPeaksInTheMirrorDirection) {
    for (const double incidence : {0.0, 30.0, 60.0}) {
        lighting::Material m;
        m.rd = glm::vec3(0.0f); // the specular lobe alone
        const auto lobe = sampleLobe(id("phong"), m, incidence, LobePlane::Tangent);
        EXPECT_NEAR(lobeSampleDegrees(peakSample(lobe)), incidence, 0.25) << incidence;
        EXPECT_NEAR(lobe[static_cast<std::size_t>(peakSample(lobe))], 1.0, 1e-3);
    }
}

TEST(LobePlot, LambertIsTheSameEverywhereAndIsotropic) {
    const lighting::Material m;
    const auto t = sampleLobe(id("lambert"), m, 45, LobePlane::Tangent);
    const auto b = sampleLobe(id("lambert"), m, 45, LobePlane::Bitangent);
    const auto [lo, hi] = std::minmax_element(t.begin(), t.end());
    EXPECT_NEAR(*lo, *hi, 1e-12);
    EXPECT_EQ(t, b);
}

TEST(LobePlot, AnisotropicModelsDifferBetweenThePlanes) {
    const lighting::Material m;
    for (const char* name : {"ward", "ashikhmin-shirley"}) {
        const auto t = sampleLobe(id(name), m, 45, LobePlane::Tangent);
        const auto b = sampleLobe(id(name), m, 45, LobePlane::Bitangent);
        double difference = 0;
        for (std::size_t i = 0; i < t.size(); ++i) {
            difference += std::abs(t[i] - b[i]);
        }
        EXPECT_GT(difference / static_cast<double>(t.size()), 0.01) << name;
    }
}

TEST(LobePlot, AnisotropicModelsGetTwoPanels) {
    LobeRequest request;
    request.models = {id("phong"), id("blinn")};
    const std::string one = toSvg(lobePlot(request, font()));
    EXPECT_EQ(testing::xmlProblem(one), "");
    EXPECT_EQ(countOf(one, ">plane of incidence<"), 1);
    EXPECT_EQ(countOf(one, "plane of N and"), 0);
    request.models.push_back(id("ward"));
    const std::string two = toSvg(lobePlot(request, font()));
    EXPECT_EQ(testing::xmlProblem(two), "");
    expectXmllintAccepts(two, "lobe");
    EXPECT_EQ(countOf(two, ">plane of N and T (tangent direction)<"), 1);
    EXPECT_EQ(countOf(two, ">plane of N and B (bitangent direction)<"), 1);
    for (const char* legend :
         {">phong (h 32)<", ">blinn (h 32)<", ">ward (alphaX 0.1, alphaY 0.4"}) {
        EXPECT_NE(two.find(legend), std::string::npos) << legend;
    }
}

cli::Arguments lobeArguments(const std::vector<std::string>& args) {
    return cli::Arguments("plot lobe", args, materialOptions(), 0);
}

TEST(MaterialOptions, SetParametersAndNameTheOptionOnError) {
    const lighting::Material m = parseMaterialOptions(lobeArguments(
        {"--h", "40", "--rd", "0.8,0.4,0.1", "--rs", "0.5", "--distribution", "ggx"}));
    EXPECT_EQ(m.h, 40.0f);
    EXPECT_EQ(m.rd, glm::vec3(0.8f, 0.4f, 0.1f));
    EXPECT_EQ(m.rs, glm::vec3(0.5f));
    EXPECT_EQ(m.distribution, lighting::Distribution::Ggx);
    for (const auto& [args, needle] : std::vector<std::pair<std::vector<std::string>, std::string>>{
             {{"--roughness", "0"}, "--roughness '0' is out of range"},
             {{"--h", "-1"}, "--h '-1' is out of range"},
             {{"--rd", "1,2"}, "--rd '1,2' must be one number"},
             {{"--distribution", "phong"}, "beckmann or ggx"},
             {{"--smoothness", "abc"}, "--smoothness"}}) {
        try {
            parseMaterialOptions(lobeArguments(args));
            ADD_FAILURE() << "no error for " << args[0] << " " << args[1];
        } catch (const cli::UsageError& e) {
            EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
        }
    }
}

TEST(OutputFormat, ExtensionChoosesTheFormat) {
    EXPECT_EQ(outputFormat("a.svg", "-o", true), FileFormat::Svg);
    EXPECT_EQ(outputFormat("dir/b.PNG", "-o", true), FileFormat::Png);
    EXPECT_THROW(outputFormat("a.svg", "-o", false), cli::UsageError);
    EXPECT_THROW(outputFormat("a.jpg", "-o", true), cli::UsageError);
    EXPECT_THROW(outputFormat("noextension", "-o", true), cli::UsageError);
}

TEST(IndexHtml, ListsEveryFigureWithItsCaption) {
    const std::string html =
        indexHtml("t & t", {{"a.png", "(a) A", "one <b>"}, {"b.png", "(b) B", "two"}});
    EXPECT_NE(html.find("<img src=\"a.png\""), std::string::npos);
    EXPECT_NE(html.find("one &lt;b&gt;"), std::string::npos);
    EXPECT_NE(html.find("<title>t &amp; t</title>"), std::string::npos);
    EXPECT_EQ(countOf(html, "<figure>"), 2);
}

} // namespace
} // namespace shadelab::figures
