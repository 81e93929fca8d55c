// SPDX-License-Identifier: MIT
// shadelab view [SCENE] [--size WxH] [--model M] [--shading S] [--time T] [--frames N]
//               [--screenshot OUT.png] [--input FILE] [--shaders DIR] [--panel] [--preset]
//               [--exposure EV] [--tonemap T] [--samples N] [--budget MS] [--save FILE.json]
// Arguments only; the loop is Viewer's.

#include "viewer/ViewCommand.h"

#include <cctype>
#include <cstdio>
#include <filesystem>

#include "cli/Arguments.h"
#include "cli/ModelChoice.h"
#include "cli/SceneOptions.h"
#include "cli/SceneWarnings.h"
#include "scene/SceneWriter.h"
#include "viewer/KeyBindings.h"
#include "viewer/Viewer.h"

namespace shadelab::viewer {

namespace {

const char* const viewHelp =
    "usage: shadelab view [SCENE] [--size WxH] [--model M] [--shading S] [--time T]\n"
    "                     [--preset] [--exposure EV] [--tonemap T] [--samples N] [--budget MS]\n"
    "                     [--save F.json] [--save-scene S.json] [--file-lights] [--term T]\n"
    "                     [--frame-log FILE]\n"
    "                     [--frames N --screenshot OUT.png] [--input FILE] [--shaders DIR] "
    "[--panel]\n"
    "\n"
    "Opens SCENE in a window, drawn by the same renderer as `shadelab render` (docs/viewer.md).\n"
    "\n"
    "  SCENE              a scene file or built-in scene name; default four-spheres; or a\n"
    "                     model (.obj, .gltf, .glb), framed and lit (docs/scene-format.md)\n"
    "  --file-lights      a glTF model alone: its own lights and first camera, where it has them\n"
    "  --size WxH         window size; default: the scene's \"size\"\n"
    "  --model M          every material's lighting model (also for scenes loaded later)\n"
    "  --shading S        every material's shading: flat, gouraud or phong\n"
    "  --time T           scene time of the first frame, seconds (spin steps)\n"
    "  --preset           each material takes its model's preset (as keys 1-8 do)\n"
    "  --exposure EV      scale the lit colour by 2^EV; --tonemap none|reinhard|aces\n"
    "  --term T           all (default), ambient, diffuse, specular or emissive: draw only that\n"
    "                     part of the colour, before the clamp (docs/lighting.md, Term views)\n"
    "                     (key U cycles it)\n"
    "  --frames N         draw N frames (fixed 1/60 s steps), then exit\n"
    "  --screenshot OUT   with --frames: save the last frame as a PNG; without: F12's file\n"
    "  --input FILE       replay timed key and mouse events, e.g. '12 key W down'\n"
    "  --shaders DIR      where F5 reloads the GLSL from; default: the source tree's shaders/\n"
    "  --panel            draw the panel in --frames runs and in screenshots\n"
    "  --samples N        MSAA samples per pixel, 1 to 16; default 4 (1: render's pixels)\n"
    "  --budget MS        a moving frame's time: slower ones read shadows with one tap,\n"
    "                     then draw at half resolution; default 33, 0 none (--frames: none)\n"
    "  --save FILE.json   where Ctrl+S saves the scene; default <scene name>-view.json\n"
    "  --save-scene S.json  write the scene as opened to S.json first (and Ctrl+S there too)\n"
    "  --frame-log FILE   when the viewer closes, each frame's milliseconds and how it was\n"
    "                     drawn (moving or at rest, budget step, samples), with medians\n"
    "\n"
    "Needs a display; without one, `shadelab render` makes the same picture headless.\n"
    "\n"
    "keys and mouse (every binding; docs/viewer.md has the same table):\n";

int parseFrames(const std::string& text) {
    const double value = cli::parseNumber(text, "--frames");
    if (value < 1.0 || value > 1e7 || value != static_cast<double>(static_cast<int>(value))) {
        throw cli::UsageError("view: --frames '" + text + "' should be a whole number >= 1");
    }
    return static_cast<int>(value);
}

// Checked before the window opens, so a slip costs no frames; render's -o has the same rule.
void checkScreenshotName(const std::string& file) {
    std::string extension = std::filesystem::path(file).extension().string();
    for (char& c : extension) {
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
    if (extension != ".png") {
        const std::string stem = std::filesystem::path(file).stem().string();
        throw cli::UsageError("view: --screenshot '" + file +
                              "' must end in .png; view writes PNG screenshots, e.g. "
                              "--screenshot " +
                              (stem.empty() ? "frame" : stem) + ".png");
    }
    if (std::filesystem::is_directory(file)) {
        throw cli::UsageError("view: --screenshot '" + file + "' is a directory; give a file name");
    }
}

} // namespace

int viewCommand(const std::vector<std::string>& args) {
    const cli::Arguments parsed("view", args,
                                cli::withSceneOptions({{"--frames", ""},
                                                       {"--screenshot", ""},
                                                       {"--input", ""},
                                                       {"--shaders", ""},
                                                       {"--samples", ""},
                                                       {"--budget", ""},
                                                       {"--save", ""},
                                                       {"--save-scene", ""},
                                                       {"--frame-log", ""},
                                                       {"--panel", "", false}}),
                                1);
    if (parsed.wantsHelp()) {
        std::fputs(viewHelp, stdout);
        std::fputs(keyTableText().c_str(), stdout);
        return 0;
    }
    ViewerOptions options;
    if (const auto text = parsed.value("--frames")) {
        options.frames = parseFrames(*text);
    }
    if (const auto text = parsed.value("--model")) {
        // A model file too (cli/ModelChoice.h); a reload keeps it, as it keeps a name.
        const cli::ModelChoice choice = cli::parseModelChoice(*text, "--model");
        if (choice.file) {
            options.overrides.modelFile = choice.file;
        } else {
            options.overrides.model = choice.id;
        }
    }
    if (const auto text = parsed.value("--shading")) {
        options.overrides.shading = cli::parseShading(*text, "--shading");
    }
    if (const auto text = parsed.value("--screenshot")) {
        checkScreenshotName(*text);
        options.screenshot = *text;
    }
    if (const auto text = parsed.value("--input")) {
        options.input = *text;
    }
    if (const auto text = parsed.value("--shaders")) {
        options.shaderDirectory = *text;
    }
    options.panel = parsed.has("--panel");
    options.overrides.preset = parsed.has("--preset");
    options.overrides.term = cli::parseTerm(parsed); // parseSceneRequest checks a model file
    options.samples = cli::parseSamples(parsed.value("--samples"), 4);
    if (const auto text = parsed.value("--budget")) {
        const double budget = cli::parseNumber(*text, "--budget");
        if (!(budget >= 0.0 && budget <= 10000.0)) {
            throw cli::UsageError("view: --budget '" + *text +
                                  "' should be milliseconds from 0 (no budget) to 10000, e.g. "
                                  "--budget 33");
        }
        options.frameBudgetMilliseconds = budget;
    }
    if (const auto text = parsed.value("--save")) {
        if (std::filesystem::path(*text).extension() != ".json") {
            throw cli::UsageError("view: --save '" + *text +
                                  "' must end in .json; Ctrl+S writes a scene file");
        }
        options.saveScene = *text;
    }
    const std::optional<std::filesystem::path> saveScene = cli::parseSaveScene(parsed, "view");
    if (saveScene && !options.saveScene) {
        options.saveScene = *saveScene;
    }
    if (const auto text = parsed.value("--frame-log")) {
        if (std::filesystem::is_directory(*text)) {
            throw cli::UsageError(
                "view: --frame-log '" + *text +
                "' is a directory; give a file name, e.g. --frame-log frames.txt");
        }
        options.frameLog = *text;
    }
    cli::SceneRequest request = cli::parseSceneRequest(parsed);
    if (saveScene) {
        scene::writeSceneFile(request.scene, *saveScene, request.size);
        std::printf("shadelab view: wrote the scene to %s\n", saveScene->string().c_str());
    }
    options.windowSize = request.size;
    options.startTimeSeconds = request.timeSeconds;

    Viewer viewer(std::move(options), std::move(request.scene));
    cli::printWarnings(request.warnings, "view"); // the window is open: nothing failed
    return viewer.run();
}

} // namespace shadelab::viewer
