// SPDX-License-Identifier: MIT
// shadelab sweep [SCENE] --model M --param P --values a,b,c [-o sweep.png] [--shading S]
//                [--size WxH] [--time T] [--preset] [--h 40 ...] [--theme T] [--samples N]

#include <chrono>
#include <cstdio>

#include "cli/SceneOptions.h"
#include "cli/SceneWarnings.h"
#include "figures/CommandSupport.h"
#include "figures/FigureCommands.h"
#include "figures/MaterialOptions.h"
#include "figures/SlideOptions.h"
#include "figures/SweepFigure.h"
#include "io/PngFile.h"
#include "lighting/Registry.h"
#include "platform/HeadlessContext.h"
#include "scene/SceneLoader.h"

namespace shadelab::figures {
namespace {

const char* sweepHelp =
    "usage: shadelab sweep [SCENE] --model M --param P --values A,B,... [-o FILE.png]\n"
    "                      [--shading S] [--size WxH] [--time T] [--preset] [--h H ...]\n"
    "                      [--theme dark|light] [--samples N]\n"
    "\n"
    "Renders SCENE under model M once for each value of its parameter P, side by side with a\n"
    "label each: e.g. --model phong --param h --values 1,4,16,64,128, the shininess slide.\n"
    "\n"
    "  SCENE            a scene file or built-in scene name; default compare-sphere\n"
    "  --model M        the lighting model (see shadelab models)\n"
    "  --param P        one of the parameters M reads, e.g. h, roughness, smoothness, nu\n"
    "  --values LIST    the values of P, left to right; a colour may be one grey each\n"
    "  -o FILE.png      output; default sweep.png\n"
    "  --shading S      flat, gouraud or phong; default phong\n"
    "  --size WxH       the size of one sphere's cell; default 240x180; text grows with it\n"
    "  --time T         seconds, for the scene's spin steps; default 0\n"
    "  --preset         start from M's preset material (shadelab models lists them)\n"
    "  --rd, --rs, --h, ... the other parameters, as compare takes them\n"
    "  --theme T        dark: the scene's background (default); light: white\n"
    "  --samples N      MSAA samples per pixel, 1 to 16; default 4\n"
    "\n"
    "On an error it prints one line, exits non-zero, and writes no file.\n";

std::string readsList(const lighting::ModelInfo& info) {
    std::string list;
    for (const std::string_view key : info.parameters) {
        list += (list.empty() ? "" : ", ") + std::string(key);
    }
    return list;
}

} // namespace

int sweepCommand(const std::vector<std::string>& args) {
    const std::string command = "sweep";
    struct Parsed {
        bool help = false;
        std::string output, sceneName;
        SweepRequest request;
    };
    const Parsed p = checkArguments(command, [&] {
        std::vector<cli::OptionSpec> options = materialOptions();
        for (const char* name : {"--model", "--param", "--values", "--shading", "--size", "--time",
                                 "--theme", "--samples"}) {
            options.push_back({name, "", true});
        }
        options.push_back({"--output", "-o", true});
        options.push_back({"--preset", "", false});
        const cli::Arguments parsed(command, args, options, 1);
        Parsed r;
        r.help = parsed.wantsHelp();
        if (r.help) {
            return r;
        }
        r.output = parsed.value("--output").value_or("sweep.png");
        outputFormat(r.output, "-o", false);
        const auto model = parsed.value("--model");
        const auto param = parsed.value("--param");
        const auto values = parsed.value("--values");
        if (!model || !param || !values) {
            throw cli::UsageError(
                "--model, --param and --values are all needed, e.g. shadelab sweep --model "
                "phong --param h --values 1,4,16,64,128");
        }
        r.request.model = cli::parseModel(*model, "--model");
        const lighting::ModelInfo& info = lighting::model(r.request.model);
        bool reads = false;
        for (const std::string_view key : info.parameters) {
            reads = reads || key == *param;
        }
        if (!reads || !isMaterialParameter(*param)) {
            std::vector<std::string> keys;
            for (const std::string_view key : info.parameters) {
                keys.emplace_back(key);
            }
            throw cli::UsageError("--param '" + *param + "' is not a parameter of " +
                                  std::string(info.name) + cli::didYouMean(*param, keys) + " (" +
                                  std::string(info.name) + " reads " + readsList(info) + ")");
        }
        r.request.parameter = *param;
        // A colour's value is one grey here, so the commas can separate the values.
        for (const std::string& value : cli::splitList(*values, "--values")) {
            r.request.edits.push_back(parseParameterEdit(*param, value, "--values"));
            r.request.values.push_back(value);
        }
        if (const auto text = parsed.value("--shading")) {
            r.request.shading = cli::parseShading(*text, "--shading");
        }
        if (const auto text = parsed.value("--size")) {
            r.request.cell = cli::parseSize(*text, "--size");
        }
        if (const auto text = parsed.value("--time")) {
            r.request.timeSeconds = cli::parseNumber(*text, "--time");
        }
        const SlideOptions slide = parseSlideOptions(parsed);
        r.request.theme = slide.theme;
        r.request.samples = slide.samples;
        r.request.materials = slide.materials;
        const auto columns = static_cast<long long>(r.request.values.size());
        if (columns * r.request.cell.width > maxSheetPixels) {
            throw cli::UsageError(
                "--values has " + std::to_string(columns) + " values, which at --size " +
                std::to_string(r.request.cell.width) + " wide makes the row " + "wider than " +
                std::to_string(maxSheetPixels) + " pixels; give fewer values or smaller cells");
        }
        r.sceneName = parsed.positionals().empty() ? "compare-sphere" : parsed.positionals()[0];
        return r;
    });
    if (p.help) {
        std::fputs(sweepHelp, stdout);
        return 0;
    }
    scene::Scene scene = scene::loadScene(p.sceneName);
    const std::vector<std::string> warnings = cli::sceneWarnings(scene);

    const auto start = std::chrono::steady_clock::now();
    const Font font;
    platform::HeadlessContext context;
    render::Renderer renderer;
    const io::Image sheet = renderSweepFigure(scene, p.request, renderer, font);
    io::writePng(p.output, sheet);
    const auto elapsed = std::chrono::duration_cast<std::chrono::milliseconds>(
        std::chrono::steady_clock::now() - start);
    cli::printWarnings(warnings, command);
    std::printf("shadelab: swept %s's %s over %zu value%s of %s (%dx%d) in %lld ms -> %s\n",
                std::string(lighting::model(p.request.model).name).c_str(),
                p.request.parameter.c_str(), p.request.values.size(),
                p.request.values.size() == 1 ? "" : "s", scene.name.c_str(), sheet.width(),
                sheet.height(), static_cast<long long>(elapsed.count()), p.output.c_str());
    return 0;
}

} // namespace shadelab::figures
