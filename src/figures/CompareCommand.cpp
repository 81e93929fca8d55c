// shadelab compare [SCENE] [-o grid.png] [--models a,b] [--shadings x,y] [--size WxH] [--time T]

#include <chrono>
#include <cstdio>
#include <iterator>

#include "cli/SceneOptions.h"
#include "figures/CommandSupport.h"
#include "figures/CompareFigure.h"
#include "figures/FigureCommands.h"
#include "io/PngFile.h"
#include "lighting/Registry.h"
#include "platform/HeadlessContext.h"
#include "scene/SceneLoader.h"

namespace shadelab::figures {
namespace {

const char* compareHelp =
    "usage: shadelab compare [SCENE] [-o FILE.png] [--models a,b,...] [--shadings x,y,...]\n"
    "                        [--size WxH] [--time T]\n"
    "\n"
    "Renders SCENE headless under each lighting model (a row each) in each shading mode (a\n"
    "column each) and writes one labelled PNG grid.\n"
    "\n"
    "  SCENE            a scene file or built-in scene name; default: compare-sphere, one\n"
    "                   coarse sphere lit from the upper left (built into this command)\n"
    "  -o FILE.png      output; default compare.png\n"
    "  --models LIST    rows, e.g. lambert,phong,blinn; default: all 8 models\n"
    "  --shadings LIST  columns, e.g. flat,phong; default: flat,gouraud,phong\n"
    "  --size WxH       the size of one cell in pixels; default 240x180\n"
    "  --time T         seconds, for the scene's spin steps; default 0\n"
    "\n"
    "On an error it prints one line, exits non-zero, and writes no file.\n";

constexpr int maxSheetPixels = 16384; // keeps the sheet a size that PNG viewers open

} // namespace

int compareCommand(const std::vector<std::string>& args) {
    const std::string command = "compare";
    struct Parsed {
        bool help = false;
        std::string output, sceneName;
        CompareRequest request;
    };
    const Parsed p = checkArguments(command, [&] {
        const cli::Arguments parsed(command, args,
                                    {{"--output", "-o"},
                                     {"--models", ""},
                                     {"--shadings", ""},
                                     {"--size", ""},
                                     {"--time", ""}},
                                    1);
        Parsed r;
        r.help = parsed.wantsHelp();
        if (r.help) {
            return r;
        }
        r.output = parsed.value("--output").value_or("compare.png");
        outputFormat(r.output, "-o", false);
        if (const auto text = parsed.value("--models")) {
            for (const std::string& name : cli::splitList(*text, "--models")) {
                r.request.models.push_back(cli::parseModel(name, "--models"));
            }
        } else {
            for (std::size_t i = 0; i < lighting::models().size(); ++i) {
                r.request.models.push_back(static_cast<lighting::ModelId>(i));
            }
        }
        if (const auto text = parsed.value("--shadings")) {
            for (const std::string& name : cli::splitList(*text, "--shadings")) {
                r.request.shadings.push_back(cli::parseShading(name, "--shadings"));
            }
        } else {
            r.request.shadings.assign(std::begin(lighting::allShadings),
                                      std::end(lighting::allShadings));
        }
        if (const auto text = parsed.value("--size")) {
            r.request.cell = cli::parseSize(*text, "--size");
        }
        if (const auto text = parsed.value("--time")) {
            r.request.timeSeconds = cli::parseNumber(*text, "--time");
        }
        const auto columns = static_cast<long long>(r.request.shadings.size());
        const auto rows = static_cast<long long>(r.request.models.size());
        if (columns * r.request.cell.width > maxSheetPixels ||
            rows * r.request.cell.height > maxSheetPixels) {
            throw cli::UsageError("--size " + std::to_string(r.request.cell.width) + "x" +
                                  std::to_string(r.request.cell.height) +
                                  " makes the grid larger than " + std::to_string(maxSheetPixels) +
                                  " pixels; choose smaller cells, e.g. --size 240x180");
        }
        r.sceneName = parsed.positionals().empty() ? "" : parsed.positionals()[0];
        return r;
    });
    if (p.help) {
        std::fputs(compareHelp, stdout);
        return 0;
    }
    scene::Scene scene = p.sceneName.empty() ? compareSphereScene() : scene::loadScene(p.sceneName);

    const auto start = std::chrono::steady_clock::now();
    const Font font;
    platform::HeadlessContext context;
    render::Renderer renderer;
    const io::Image sheet = renderCompareFigure(scene, p.request, renderer, font);
    io::writePng(p.output, sheet);
    const auto elapsed = std::chrono::duration_cast<std::chrono::milliseconds>(
        std::chrono::steady_clock::now() - start);
    std::printf("shadelab: compared %zu models x %zu shadings of %s (%dx%d) in %lld ms -> %s\n",
                p.request.models.size(), p.request.shadings.size(), scene.name.c_str(),
                sheet.width(), sheet.height(), static_cast<long long>(elapsed.count()),
                p.output.c_str());
    return 0;
}

} // namespace shadelab::figures
