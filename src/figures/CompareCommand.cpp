// SPDX-License-Identifier: MIT
// shadelab compare [SCENE] [-o grid.png] [--models a,b] [--shadings x,y] [--size WxH] [--time T]
//                  [--layout L] [--preset] [--h 40 ...] [--labels params] [--theme T] [--samples N]
//                  [--term T]

#include <chrono>
#include <cstdio>
#include <iterator>
#include <utility>

#include "cli/ModelChoice.h"
#include "cli/SceneOptions.h"
#include "cli/SceneWarnings.h"
#include "figures/CommandSupport.h"
#include "figures/CompareFigure.h"
#include "figures/FigureCommands.h"
#include "figures/MaterialOptions.h"
#include "figures/SlideOptions.h"
#include "io/PngFile.h"
#include "lighting/Registry.h"
#include "platform/HeadlessContext.h"
#include "scene/SceneLoader.h"

namespace shadelab::figures {
namespace {

const char* compareHelp =
    "usage: shadelab compare [SCENE] [-o FILE.png] [--models a,b,...] [--shadings x,y,...]\n"
    "                        [--size WxH] [--time T] [--layout portrait|landscape]\n"
    "                        [--no-preset | --preset]\n"
    "                        [--h H --rs RS ...] [--labels names|params] [--theme dark|light]\n"
    "                        [--samples N] [--term T]\n"
    "\n"
    "Renders SCENE headless under each lighting model in each shading mode and writes one\n"
    "labelled PNG grid.\n"
    "\n"
    "  SCENE            a scene file or built-in scene name; default compare-sphere, one\n"
    "                   coarse sphere lit from the upper left\n"
    "  -o FILE.png      output; default compare.png\n"
    "  --models LIST    e.g. lambert,phong,blinn; default: all 8 models; a model file\n"
    "                   (PATH.brdf) may stand beside them, e.g. phong,my-phong.brdf\n"
    "  --shadings LIST  e.g. flat,phong; default: flat,gouraud,phong\n"
    "  --size WxH       the size of one cell in pixels; default 240x180; text grows with it\n"
    "  --time T         seconds, for the scene's spin steps; default 0\n"
    "  --layout L       portrait: a row per model (default); landscape: a column per model\n"
    "  --no-preset      each model with its raw defaults; without it, each model has its\n"
    "                   preset material (shadelab models lists them), as the title says\n"
    "  --preset         the default, accepted for scripts that name it\n"
    "{material options}"
    "                   set that parameter of every material, after the preset\n"
    "  --labels L       names: each cell's model and mode (default); params: its parameters\n"
    "  --theme T        dark: the scene's background (default); light: white, for white slides\n"
    "  --samples N      MSAA samples per pixel, 1 to 16; default 4\n"
    "  --term T         all (default), ambient, diffuse, specular or emissive: every cell\n"
    "                   shows only that part of the colour (docs/lighting.md, Term views)\n"
    "\n"
    "On an error it prints one line, exits non-zero, and writes no file.\n";

} // namespace

int compareCommand(const std::vector<std::string>& args) {
    const std::string command = "compare";
    struct Parsed {
        bool help = false;
        std::string output, sceneName;
        CompareRequest request;
    };
    const Parsed p = checkArguments(command, [&] {
        std::vector<cli::OptionSpec> options = materialOptions();
        for (const char* name : {"--models", "--shadings", "--size", "--time", "--layout",
                                 "--labels", "--theme", "--samples", "--term"}) {
            options.push_back({name, "", true});
        }
        options.push_back({"--output", "-o", true});
        options.push_back({"--preset", "", false});
        options.push_back({"--no-preset", "", false});
        const cli::Arguments parsed(command, args, options, 1);
        Parsed r;
        r.help = parsed.wantsHelp();
        if (r.help) {
            return r;
        }
        r.output = parsed.value("--output").value_or("compare.png");
        outputFormat(r.output, "-o", false);
        if (const auto text = parsed.value("--models")) {
            for (const std::string& name : cli::splitList(*text, "--models")) {
                // A built-in name or a model file (cli/ModelChoice.h).
                const cli::ModelChoice choice = cli::parseModelChoice(name, "--models");
                r.request.models.push_back(choice.file ? lighting::defaultModel() : choice.id);
                r.request.modelFiles.push_back(choice.file);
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
        if (const auto text = parsed.value("--layout")) {
            r.request.layout =
                cli::choice(*text, "--layout", {"portrait", "landscape"}) == "landscape"
                    ? Layout::Landscape
                    : Layout::Portrait;
        }
        if (const auto text = parsed.value("--labels")) {
            r.request.parameterLabels =
                cli::choice(*text, "--labels", {"names", "params"}) == "params";
        }
        r.request.term = cli::parseTerm(parsed);
        for (const auto& file : r.request.modelFiles) {
            if (file) {
                cli::checkTermForModelFile(*file, r.request.term);
            }
        }
        const SlideOptions slide = parseSlideOptions(parsed);
        r.request.theme = slide.theme;
        r.request.samples = slide.samples;
        r.request.materials = slide.materials;
        // The first grid a student sees shows every model at its best: with the raw defaults
        // Cook-Torrance has no visible highlight and Strauss is a washed-out disc.
        if (parsed.has("--preset") && parsed.has("--no-preset")) {
            throw cli::UsageError("--preset and --no-preset contradict each other; give one "
                                  "(the preset is the default)");
        }
        r.request.materials.preset = !parsed.has("--no-preset");
        auto columns = static_cast<long long>(r.request.shadings.size());
        auto rows = static_cast<long long>(r.request.models.size());
        if (r.request.layout == Layout::Landscape) {
            std::swap(columns, rows);
        }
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
        // The parameter options come from the table, so the help lists every one there is.
        std::string help = compareHelp;
        const std::string marker = "{material options}";
        help.replace(help.find(marker), marker.size(), materialOptionsHelp());
        std::fputs(help.c_str(), stdout);
        return 0;
    }
    scene::Scene scene = p.sceneName.empty() ? compareSphereScene() : scene::loadScene(p.sceneName);
    const std::vector<std::string> warnings = cli::sceneWarnings(scene);

    const auto start = std::chrono::steady_clock::now();
    const Font font;
    platform::HeadlessContext context;
    render::Renderer renderer;
    const io::Image sheet = renderCompareFigure(scene, p.request, renderer, font);
    io::writePng(p.output, sheet);
    const auto elapsed = std::chrono::duration_cast<std::chrono::milliseconds>(
        std::chrono::steady_clock::now() - start);
    cli::printWarnings(warnings, command);
    const std::size_t models = p.request.models.size(), shadings = p.request.shadings.size();
    std::printf("shadelab: compared %zu model%s x %zu shading%s of %s (%dx%d) in %lld ms -> %s\n",
                models, models == 1 ? "" : "s", shadings, shadings == 1 ? "" : "s",
                scene.name.c_str(), sheet.width(), sheet.height(),
                static_cast<long long>(elapsed.count()), p.output.c_str());
    return 0;
}

} // namespace shadelab::figures
