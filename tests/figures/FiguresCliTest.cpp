// SPDX-License-Identifier: MIT
// The figure commands as a user runs them: the built shadelab binary in a fresh directory.
// Good arguments write exactly the files named; bad ones print one line naming the option,
// exit non-zero and leave the directory empty.

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include <sys/wait.h>

#include <gtest/gtest.h>

#include "XmlCheck.h"
#include "io/PngFile.h"

#ifndef SHADELAB_BINARY
#error "SHADELAB_BINARY must name the built shadelab executable"
#endif

namespace shadelab {
namespace {

namespace fs = std::filesystem;

struct RunResult {
    int exitCode = -1;
    std::string out, err;
};

std::string readFile(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string quote(const std::string& arg) {
    std::string q = "'";
    for (const char c : arg) {
        q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    }
    return q + "'";
}

// A working directory for the command, and a separate one for its captured output, so that
// "no files left behind" can look at the whole working directory.
class Sandbox {
public:
    Sandbox() {
        std::random_device random;
        root_ = fs::temp_directory_path() / ("shadelab-figures-cli-" + std::to_string(random()));
        fs::create_directories(root_ / "work");
        fs::create_directories(root_ / "capture");
    }
    ~Sandbox() {
        std::error_code ec;
        fs::remove_all(root_, ec);
    }
    Sandbox(const Sandbox&) = delete;
    Sandbox& operator=(const Sandbox&) = delete;

    fs::path work() const { return root_ / "work"; }

    RunResult run(const std::vector<std::string>& args) const {
        std::string command = "cd " + quote(work().string()) + " && " + quote(SHADELAB_BINARY);
        for (const std::string& a : args) {
            command += " " + quote(a);
        }
        command += " > " + quote((root_ / "capture" / "out").string()) + " 2> " +
                   quote((root_ / "capture" / "err").string());
        const int status = std::system(command.c_str());
        RunResult r;
        r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        r.out = readFile(root_ / "capture" / "out");
        r.err = readFile(root_ / "capture" / "err");
        return r;
    }

    // Every file and directory under the working directory, relative to it.
    std::vector<std::string> entries() const {
        std::vector<std::string> names;
        for (const auto& e : fs::recursive_directory_iterator(work())) {
            names.push_back(fs::relative(e.path(), work()).string());
        }
        std::sort(names.begin(), names.end());
        return names;
    }

private:
    fs::path root_;
};

bool isOneLine(const std::string& text) {
    return !text.empty() && text.back() == '\n' && text.find('\n') == text.size() - 1;
}

struct BadCase {
    std::vector<std::string> args;
    std::string mentions; // the option or value the message must name
};

class BadArguments : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadArguments, OneLineNonZeroAndNoFiles) {
    const Sandbox box;
    const RunResult r = box.run(GetParam().args);
    EXPECT_NE(r.exitCode, 0);
    EXPECT_TRUE(isOneLine(r.err)) << r.err;
    EXPECT_NE(r.err.find(GetParam().mentions), std::string::npos) << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(box.entries(), std::vector<std::string>{}) << r.err;
}

INSTANTIATE_TEST_SUITE_P(
    FigureCommands, BadArguments,
    ::testing::Values(
        BadCase{{"compare", "--models", "phong,blin"}, "blinn"},
        BadCase{{"compare", "--shadings", "smooth"}, "--shadings"},
        BadCase{{"compare", "--size", "160by120"}, "--size"},
        BadCase{{"compare", "--size", "16000x16000"}, "--size"},
        BadCase{{"compare", "-o", "grid.jpg"}, "-o 'grid.jpg'"},
        BadCase{{"compare", "--models", "phong,,blinn"}, "--models"},
        BadCase{{"compare", "no-such-scene"}, "no-such-scene"},
        BadCase{{"compare", "--colour", "red"}, "--colour"},
        BadCase{{"compare", "-o", "missing-dir/grid.png", "--size", "32x24", "--models", "lambert",
                 "--shadings", "flat"},
                "missing-dir"},
        BadCase{{"plot"}, "shininess"}, BadCase{{"plot", "shinyness"}, "shininess"},
        BadCase{{"plot", "shininess", "-o", "plot.pdf"}, "-o 'plot.pdf'"},
        BadCase{{"plot", "shininess", "--h", "1,-2"}, "--h"},
        BadCase{{"plot", "shininess", "--h", "1,x"}, "--h"},
        BadCase{{"plot", "shininess", "--h", "1,2,3,4,5,6,7,8,9,10,11"}, "--h"},
        BadCase{{"plot", "lobe"}, "--model"},
        BadCase{{"plot", "lobe", "--model", "constant"}, "constant"},
        BadCase{{"plot", "lobe", "--model", "phong", "--incidence", "90"}, "--incidence"},
        BadCase{{"plot", "lobe", "--model", "phong", "--roughness", "0"}, "--roughness"},
        BadCase{{"plot", "lobe", "--model", "phong", "--rd", "1,2"}, "--rd"},
        BadCase{{"plot", "lobe", "--model", "cook-torrance", "--distribution", "gauss"},
                "--distribution"},
        BadCase{{"plot", "lobe", "--model", "phong", "-o", "lobe.txt"}, "-o 'lobe.txt'"},
        BadCase{{"compare", "--layout", "wide"}, "--layout"},
        BadCase{{"compare", "--preset", "--no-preset"}, "--no-preset"},
        BadCase{{"compare", "--labels", "all"}, "--labels"},
        BadCase{{"compare", "--theme", "white"}, "--theme"},
        BadCase{{"compare", "--samples", "0"}, "--samples"},
        BadCase{{"compare", "--roughness", "0"}, "--roughness"},
        BadCase{{"sweep", "--model", "phong", "--param", "h"}, "--values"},
        BadCase{{"sweep", "--model", "phong", "--param", "roughness", "--values", "0.1"},
                "roughness"},
        BadCase{{"sweep", "--model", "phong", "--param", "h", "--values", "1,-4"}, "--values"},
        BadCase{{"sweep", "--model", "phong", "--param", "h", "--values", "1", "-o", "s.jpg"},
                "-o 's.jpg'"},
        BadCase{{"pitfalls", "--size", "10x10"}, "--size"},
        BadCase{{"pitfalls", "--size", "axb"}, "--size"}, BadCase{{"pitfalls", "extra"}, "extra"}));

TEST(FigureCommands, ErrorsNameTheCommand) {
    const Sandbox box;
    EXPECT_NE(box.run({"compare", "--size", "1x"}).err.find("shadelab compare: error: --size"),
              std::string::npos);
    EXPECT_NE(
        box.run({"plot", "lobe", "--model", "x"}).err.find("shadelab plot lobe: error: --model"),
        std::string::npos);
}

TEST(FigureCommands, PitfallsIntoAFileIsAnErrorAndLeavesTheFile) {
    const Sandbox box;
    std::ofstream(box.work() / "taken") << "keep me";
    const RunResult r = box.run({"pitfalls", "-o", "taken"});
    EXPECT_NE(r.exitCode, 0);
    EXPECT_TRUE(isOneLine(r.err)) << r.err;
    EXPECT_NE(r.err.find("-o 'taken'"), std::string::npos) << r.err;
    EXPECT_EQ(box.entries(), std::vector<std::string>{"taken"});
    EXPECT_EQ(readFile(box.work() / "taken"), "keep me");
}

TEST(FigureCommands, PlotShininessWritesExactlyTheNamedSvgOrPng) {
    const Sandbox box;
    RunResult r = box.run({"plot", "shininess", "-o", "curves.svg", "--h", "1,8,64"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(box.entries(), std::vector<std::string>{"curves.svg"});
    const std::string svg = readFile(box.work() / "curves.svg");
    EXPECT_EQ(testing::xmlProblem(svg), "");
    EXPECT_NE(svg.find(">h = 64<"), std::string::npos);

    r = box.run({"plot", "shininess", "-o", "curves.png"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(box.entries(), (std::vector<std::string>{"curves.png", "curves.svg"}));
    const io::Image png = io::readPng(box.work() / "curves.png");
    EXPECT_EQ(png.width(), 760);
    EXPECT_EQ(png.height(), 460);
}

TEST(FigureCommands, PlotShininessDefaultsToShininessSvg) {
    const Sandbox box;
    const RunResult r = box.run({"plot", "shininess"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(box.entries(), std::vector<std::string>{"shininess.svg"});
}

TEST(FigureCommands, PlotLobeWritesSvgAndPng) {
    const Sandbox box;
    RunResult r = box.run({"plot", "lobe", "--model", "phong,ward", "--h", "40", "--alphaX", "0.2",
                           "--incidence", "30", "-o", "lobe.svg"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const std::string svg = readFile(box.work() / "lobe.svg");
    EXPECT_EQ(testing::xmlProblem(svg), "");
    EXPECT_NE(svg.find(">phong (h 40)<"), std::string::npos);
    EXPECT_NE(svg.find("alphaX 0.2"), std::string::npos);
    EXPECT_NE(svg.find("L at 30\u00b0 from N"), std::string::npos);
    r = box.run({"plot", "lobe", "--model=blinn", "-o", "blinn.png"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(box.entries(), (std::vector<std::string>{"blinn.png", "lobe.svg"}));
    EXPECT_GT(io::readPng(box.work() / "blinn.png").width(), 500);
}

TEST(FigureCommands, CompareWritesOneGridOfTheRequestedShape) {
    const Sandbox box;
    const RunResult r = box.run({"compare", "--models", "lambert,phong", "--shadings", "flat,phong",
                                 "--size", "64x48", "-o", "grid.png"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(box.entries(), std::vector<std::string>{"grid.png"});
    const io::Image grid = io::readPng(box.work() / "grid.png");
    // 2 columns of 64 plus labels and margins across; 2 rows of 48 plus captions and headers.
    EXPECT_GT(grid.width(), 2 * 64 + 40);
    EXPECT_LT(grid.width(), 2 * 64 + 200);
    EXPECT_GT(grid.height(), 2 * 48 + 40);
}

TEST(FigureCommands, CompareSaysOneModelAndOneShadingInTheSingular) {
    const Sandbox box;
    const RunResult r = box.run({"compare", "--models", "phong", "--shadings", "phong", "--size",
                                 "32x24", "--preset", "--layout", "landscape", "--labels", "params",
                                 "--theme", "light", "--samples", "2", "--h", "8"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("compared 1 model x 1 shading of compare-sphere"), std::string::npos)
        << r.out;
}

TEST(FigureCommands, SweepWritesOneRow) {
    const Sandbox box;
    const RunResult r = box.run(
        {"sweep", "--model", "phong", "--param", "h", "--values", "1,4,16", "--size", "48x36"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(box.entries(), std::vector<std::string>{"sweep.png"});
    const io::Image row = io::readPng(box.work() / "sweep.png");
    EXPECT_GT(row.width(), 3 * 48);
    EXPECT_LT(row.height(), 48 + 100) << "one row of cells";
}

TEST(FigureCommands, CompareRendersAGivenSceneFile) {
    const Sandbox box;
    const RunResult r = box.run({"compare", "four-spheres", "--models", "phong", "--shadings",
                                 "gouraud", "--size", "64x36"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(box.entries(), std::vector<std::string>{"compare.png"});
    EXPECT_NE(r.out.find("four-spheres"), std::string::npos) << r.out;
}

TEST(FigureCommands, PitfallsWritesThirteenFiguresAndAnIndex) {
    const Sandbox box;
    const RunResult r = box.run({"pitfalls", "-o", "out/pitfalls", "--size", "96x64"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const std::vector<std::string> expected{"out",
                                            "out/pitfalls",
                                            "out/pitfalls/a-no-depth-test.png",
                                            "out/pitfalls/b-normals-by-model-matrix.png",
                                            "out/pitfalls/c-attribute-offset.png",
                                            "out/pitfalls/d-specular-facing-guard.png",
                                            "out/pitfalls/e-fixed-aspect-ratio.png",
                                            "out/pitfalls/f-degrees-as-radians.png",
                                            "out/pitfalls/g-blinn-exponent.png",
                                            "out/pitfalls/h-shadow-acne.png",
                                            "out/pitfalls/i-peter-panning.png",
                                            "out/pitfalls/index.html",
                                            "out/pitfalls/j-map-resolution.png",
                                            "out/pitfalls/k-hard-versus-pcf.png",
                                            "out/pitfalls/l-shadow-swimming.png",
                                            "out/pitfalls/m-texture-filtering.png",
                                            "out/pitfalls/n-sky-mirrored-in-full.png"};
    EXPECT_EQ(box.entries(), expected);
    const std::string html = readFile(box.work() / "out/pitfalls/index.html");
    for (std::size_t i = 2; i < expected.size(); ++i) {
        const std::string name = fs::path(expected[i]).filename().string();
        if (name == "index.html") {
            continue; // sorted among the figures, after (i)
        }
        EXPECT_NE(html.find("src=\"" + name + "\""), std::string::npos) << name;
    }
    EXPECT_EQ(testing::xmlProblem(html.substr(html.find("<html"))), "");
}

TEST(FigureCommands, HelpForEachCommand) {
    const Sandbox box;
    for (const std::vector<std::string>& args : {std::vector<std::string>{"compare", "--help"},
                                                 {"plot", "--help"},
                                                 {"plot", "lobe", "--help"},
                                                 {"pitfalls", "--help"},
                                                 {"sweep", "--help"}}) {
        const RunResult r = box.run(args);
        EXPECT_EQ(r.exitCode, 0) << args[0];
        EXPECT_NE(r.out.find("usage: shadelab"), std::string::npos) << args[0];
    }
    EXPECT_EQ(box.entries(), std::vector<std::string>{});
}

} // namespace
} // namespace shadelab
