// SPDX-License-Identifier: MIT
// shadelab animate [SCENE] --to T1 [--from T0] [--fps N] [-o OUT] [--orbit DEG_PER_S] ...
// The frames `render --time` gives, over a range of times, as numbered PNGs, a GIF or an MP4.
// Everything is checked before the first frame is drawn, so a mistake writes nothing; frames
// go to a FrameFolder one by one and in order, so an interrupted run resumes where it stopped.

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <stdexcept>

#include "app/AnimateFrames.h"
#include "app/Commands.h"
#include "app/Ffmpeg.h"
#include "app/FrameFolder.h"
#include "app/Interrupt.h"
#include "app/Version.h"
#include "cli/AnimationPlan.h"
#include "cli/Arguments.h"
#include "cli/SceneOptions.h"
#include "cli/SceneWarnings.h"
#include "io/GifFile.h"
#include "io/PngFile.h"
#include "scene/OutputName.h"
#include "scene/Text.h"

namespace shadelab::app {
namespace {

namespace fs = std::filesystem;

const char* animateHelp =
    "usage: shadelab animate [SCENE] --to T1 [--from T0] [--fps N] [-o OUT] [--orbit DEG_PER_S]\n"
    "                        [--size WxH] [--samples N] [--preset] [--model M] [--shading S]\n"
    "                        [--exposure EV] [--tonemap T] [--term T] [--quiet]\n"
    "\n"
    "Renders SCENE headless at the times T0, T0 + 1/N, T0 + 2/N, ... before T1 (the pictures\n"
    "that `shadelab render --time` gives) and writes them as numbered PNGs, a GIF or an MP4.\n"
    "\n"
    "  SCENE              a scene file (.json) or a built-in scene name; default: four-spheres\n"
    "  --to T1            where the animation ends, in seconds, after T0; no frame is at T1,\n"
    "                     so --from 0 --to 1 --fps 8 is 8 frames that loop without a repeat\n"
    "  --from T0          the first frame's time in seconds; default 0\n"
    "  --fps N            frames a second, 0.1 to 240 (a GIF: at most 50); default 25\n"
    "  -o OUT             OUT/ (a trailing / or an existing folder): frame-0000.png, ...;\n"
    "                     OUT.gif: a GIF that loops, one palette of 256 colours for all frames;\n"
    "                     OUT.mp4: H.264 video, through the ffmpeg program (apt-get install\n"
    "                     ffmpeg); default: <scene name>.gif\n"
    "  --orbit DEG_PER_S  turn the camera about its target, around its up vector, by this many\n"
    "                     degrees a second from T0 on; positive is counter-clockwise from above\n"
    "  --size WxH         frame size in pixels; default: the scene's \"size\"\n"
    "  --samples N        MSAA samples per pixel, 1 to 16; default 4 (render's default is 1)\n"
    "  --preset           each material takes its model's preset (shadelab models lists them)\n"
    "  --model M          override every material's lighting model (see shadelab models)\n"
    "  --shading S        override every material's shading: flat, gouraud or phong\n"
    "  --exposure EV      scale the lit colour by 2^EV before the clamp; default 0\n"
    "  --tonemap T        none (default), reinhard or aces (docs/lighting.md)\n"
    "  --term T           all (default), ambient, diffuse, specular or emissive: draw only that\n"
    "                     part of the colour, before the clamp (docs/lighting.md, Term views)\n"
    "  --quiet            no progress bar and no summary line (also -q); the bar is drawn\n"
    "                     only on a terminal anyway\n"
    "\n"
    "Running the same command again renders only the frames that are missing: each frame is\n"
    "written whole or not at all, and Ctrl+C stops after the frame being drawn. A GIF's or an\n"
    "MP4's frames wait in OUT.frames/ until the file is written (docs/animate.md).\n"
    "On an error it prints one line, exits non-zero, and writes nothing.\n";

// A number as the record keeps it: every digit, so that 0.1 and 0.10000001 differ.
std::string exact(double value) {
    char text[40];
    std::snprintf(text, sizeof text, "%.17g", value);
    return text;
}

// FNV-1a of a scene file's bytes: an edited scene file is another animation.
std::string fileDigest(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::uint64_t hash = 14695981039346656037ull;
    for (auto it = std::istreambuf_iterator<char>(in); it != std::istreambuf_iterator<char>();
         ++it) {
        hash = (hash ^ static_cast<unsigned char>(*it)) * 1099511628211ull;
    }
    char text[24];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash));
    return text;
}

// Everything that decides the frames' pixels, for the FrameFolder's record.
FrameSettings frameSettings(const cli::Arguments& parsed, const cli::SceneRequest& request,
                            const cli::AnimationPlan& plan, int samples) {
    const std::string scene =
        parsed.positionals().empty() ? "four-spheres" : parsed.positionals()[0];
    std::error_code ec;
    FrameSettings settings{
        {"--version", versionText},
        {"--scene", scene},
        {"--scene-digest", fs::is_regular_file(scene, ec) ? fileDigest(scene) : "built-in"},
        {"--size", std::to_string(request.size.width) + "x" + std::to_string(request.size.height)},
        {"--samples", std::to_string(samples)},
        {"--from", exact(plan.from)},
        {"--to", exact(plan.to)},
        {"--fps", exact(plan.fps)},
        {"--orbit", exact(plan.orbitDegreesPerSecond)},
        {"--preset", parsed.has("--preset") ? "yes" : "no"}};
    for (const char* option : {"--model", "--shading", "--exposure", "--tonemap", "--term"}) {
        settings.emplace_back(option, parsed.value(option).value_or("-"));
    }
    return settings;
}

void encode(const cli::AnimationPlan& plan, const FrameFolder& folder,
            const std::optional<fs::path>& ffmpeg, Progress& progress) {
    if (plan.output == cli::AnimationOutput::Gif) {
        progress.note("writing the GIF");
        io::GifAnimation gif;
        gif.frameCount = plan.frames;
        gif.fps = plan.fps;
        gif.frame = [&folder](int i) {
            stopIfInterrupted();
            return io::readPng(folder.frameFile(i));
        };
        io::writeGif(plan.outputPath, gif);
    } else if (plan.output == cli::AnimationOutput::Mp4) {
        progress.note("ffmpeg is writing the MP4");
        encodeMp4(*ffmpeg, folder.dir() / "frame-%04d.png", plan.frames, plan.fps, plan.outputPath);
    }
}

} // namespace

int animateCommand(const Args& args) {
    const cli::Arguments parsed("animate", args,
                                cli::withSceneOptions({{"--output", "-o"},
                                                       {"--from", ""},
                                                       {"--to", ""},
                                                       {"--fps", ""},
                                                       {"--orbit", ""},
                                                       {"--samples", ""},
                                                       {"--quiet", "-q", false}}),
                                1);
    if (parsed.wantsHelp()) {
        std::fputs(animateHelp, stdout);
        return 0;
    }
    if (parsed.has("--time")) {
        throw cli::UsageError("animate takes the times as --from T0 --to T1, not --time; write "
                              "e.g. --from 0 --to 2 --fps 25");
    }
    // Options first, then the output, then the scene: a typo costs no loading time.
    const int samples = cli::parseSamples(parsed.value("--samples"), 4);
    const std::optional<std::string> output = parsed.value("--output");
    // Without -o the output is a GIF named after the scene, known once the scene is loaded.
    cli::AnimationPlan plan = cli::parseAnimationPlan(parsed, output.value_or("scene.gif"));
    std::optional<fs::path> ffmpeg;
    if (plan.output == cli::AnimationOutput::Mp4 && !(ffmpeg = findFfmpeg())) {
        throw std::runtime_error(*output +
                                 ": writing an MP4 needs the ffmpeg program, which is not on "
                                 "PATH; install it (apt-get install ffmpeg) or write -o "
                                 "OUT.gif or -o OUT/");
    }
    const fs::path parent = fs::path(plan.outputPath).parent_path();
    std::error_code ec;
    if (!parent.empty() && !fs::is_directory(parent, ec)) {
        throw io::IoError(plan.outputPath + ": cannot write: the directory " + parent.string() +
                          " does not exist; create it or choose another -o");
    }
    cli::SceneRequest request = cli::parseSceneRequest(parsed);
    if (!output) {
        // The scene's name is untrusted text; the default file name keeps only safe characters.
        plan.outputPath = scene::defaultOutputName(request.scene.name, ".gif");
    }
    requireFiniteFrames(request, plan);
    const bool direct = plan.output == cli::AnimationOutput::PngFolder;
    const FrameFolder folder(direct ? fs::path(plan.outputPath)
                                    : fs::path(plan.outputPath + ".frames"),
                             frameSettings(parsed, request, plan, samples));
    folder.check();

    const auto start = std::chrono::steady_clock::now();
    const bool quiet = parsed.has("--quiet");
    const InterruptScope interrupts;
    FrameCount count;
    try {
        Progress progress("frames", plan.frames, !quiet);
        renderFrames(request, plan, samples, folder, progress, count);
        encode(plan, folder, ffmpeg, progress);
    } catch (const Interrupted&) {
        std::fprintf(stderr,
                     "shadelab animate: interrupted: %d of %d frames are complete in %s; run the "
                     "same command again to go on\n",
                     completeFrames(folder, plan.frames), plan.frames,
                     scene::escapeControls(folder.dir().string()).c_str());
        return 130;
    }
    if (!direct) {
        folder.remove(plan.frames); // the file is written: its frames have done their work
    }
    const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(
                        std::chrono::steady_clock::now() - start)
                        .count();
    cli::printWarnings(request.warnings, "animate");
    if (!quiet) {
        std::printf("shadelab: animated %s, %d frames at %dx%d, %g to %g s at %g fps, in %lld ms "
                    "(%d reused) -> %s%s\n",
                    scene::printableWord(request.scene.name).c_str(), plan.frames,
                    request.size.width, request.size.height, plan.from, plan.to, plan.fps,
                    static_cast<long long>(ms), count.reused,
                    scene::escapeControls(plan.outputPath).c_str(), direct ? "/" : "");
    }
    return 0;
}

} // namespace shadelab::app
