// SPDX-License-Identifier: MIT
// shadelab render [SCENE] [-o OUT.png] [--size WxH] [--model M] [--shading S] [--time T]
//                 [--preset] [--samples N] [--exposure EV] [--tonemap T] [--term T]
// The contract is SCENE_FORMAT.md's: on any error, one line on stderr, a non-zero exit,
// and no output file (an existing one is left as it was).

#include <cctype>
#include <chrono>
#include <cstdio>
#include <filesystem>

#include <epoxy/gl.h>

#include "app/Commands.h"
#include "cli/Arguments.h"
#include "cli/SceneOptions.h"
#include "cli/SceneWarnings.h"
#include "io/PngFile.h"
#include "platform/HeadlessContext.h"
#include "render/Renderer.h"
#include "scene/FiniteCheck.h"
#include "scene/OutputName.h"
#include "scene/SceneWriter.h"
#include "scene/Text.h"

namespace shadelab::app {

static const char* renderHelp =
    "usage: shadelab render [SCENE] [-o OUT.png] [--size WxH] [--model M] [--shading S] [--time "
    "T]\n"
    "                       [--preset] [--samples N] [--exposure EV] [--tonemap T] [--timings]\n"
    "                       [--term T] [--file-lights] [--save-scene S.json]\n"
    "\n"
    "Renders SCENE headless (EGL; no display or GPU needed) and writes an 8-bit RGBA PNG.\n"
    "\n"
    "  SCENE          a scene file (.json), a built-in scene name (see shadelab scenes), or a\n"
    "                 model file (.obj, .gltf, .glb) in a default scene that frames and lights\n"
    "                 it (docs/scene-format.md); default: four-spheres, the lecture's scene\n"
    "  -o OUT.png     output file; default: <scene name>.png in the working directory\n"
    "  --size WxH     image size in pixels; default: the scene's \"size\"\n"
    "  --model M      override every material's lighting model (see shadelab models)\n"
    "  --shading S    override every material's shading: flat, gouraud or phong\n"
    "  --time T       seconds, for the scene's spin steps; default 0\n"
    "  --preset       each material takes its model's preset (shadelab models lists them)\n"
    "  --samples N    MSAA samples per pixel, 1 to 16; default 1, the reference's pixels\n"
    "  --exposure EV  scale the lit colour by 2^EV before the clamp; default 0\n"
    "  --tonemap T    none (default), reinhard x/(1+x) or aces (Narkowicz's fit), after\n"
    "                 --exposure and before the sRGB encode (docs/lighting.md)\n"
    "  --term T       all (default), ambient, diffuse, specular or emissive: draw only that\n"
    "                 part of the colour, before the clamp (docs/lighting.md, Term views)\n"
    "  --timings      also print where the time went: EGL start, compile, draw, read-back, PNG\n"
    "  --file-lights  a glTF model alone: use its own lights and first camera where it has them\n"
    "  --save-scene S.json  also write the scene drawn, to edit (paths relative to S.json)\n"
    "\n"
    "On an error it prints one line, exits non-zero, and writes no file.\n";

// `render` writes PNG only; a name that says otherwise is more likely a slip than a wish.
static void checkPngName(const std::string& output) {
    std::string extension = std::filesystem::path(output).extension().string();
    for (char& c : extension) {
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
    if (std::filesystem::is_directory(output)) {
        // Checked before rendering, so a slip costs no render time.
        throw io::IoError(output + ": is a directory; give a file name, e.g. -o " +
                          (std::filesystem::path(output) / "picture.png").string());
    }
    if (extension != ".png") {
        throw cli::UsageError("-o '" + output + "' must end in .png; render writes PNG files");
    }
}

int renderCommand(const Args& args) {
    const cli::Arguments parsed("render", args,
                                cli::withSceneOptions({{"--output", "-o"},
                                                       {"--samples", ""},
                                                       {"--timings", "", false},
                                                       {"--save-scene", ""}}),
                                1);
    if (parsed.wantsHelp()) {
        std::fputs(renderHelp, stdout);
        return 0;
    }
    // 1 sample by default: these are the pixels the reference tests hold to the CPU renderer.
    const int samples = cli::parseSamples(parsed.value("--samples"), 1);
    const std::optional<std::filesystem::path> saveScene = cli::parseSaveScene(parsed, "render");
    cli::SceneRequest request = cli::parseSceneRequest(parsed);
    // The scene's name is untrusted text; the default file name keeps only safe characters.
    const std::string output =
        parsed.value("--output").value_or(scene::defaultOutputName(request.scene.name, ".png"));
    checkPngName(output);
    scene::requireFiniteMatrices(request.scene, request.size, request.timeSeconds);

    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now();
    auto lap = start;
    // Milliseconds since the previous lap: the phases of --timings.
    const auto phase = [&lap] {
        const auto now = Clock::now();
        const double ms = std::chrono::duration<double, std::milli>(now - lap).count();
        lap = now;
        return ms;
    };
    platform::HeadlessContext context;
    const double eglMs = phase();
    render::Renderer renderer;
    render::FramebufferTarget target(request.size.width, request.size.height, samples);
    // Every program the scene needs, linked before the frame, so compile and draw time apart.
    for (const scene::Object& object : request.scene.objects) {
        if (object.mesh) {
            const scene::SurfaceMaterial& surface = request.scene.surfaceOf(object);
            renderer.programs().get(surface.params.model, surface.params.shading,
                                    render::shaderVariantOf(renderer.teachingMistakes(),
                                                            static_cast<bool>(surface.texture)));
        }
    }
    glFinish();
    const double compileMs = phase();
    renderer.render(request.scene, target, request.timeSeconds);
    glFinish();
    const double drawMs = phase();
    const io::Image image = target.readBack();
    const double readMs = phase();
    if (saveScene) {
        // The scene as drawn, at the size drawn, so `render` of it makes this picture again.
        scene::writeSceneFile(request.scene, *saveScene, request.size);
    }
    io::writePng(output, image);
    const double pngMs = phase();
    const auto elapsed =
        std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - start);
    if (parsed.has("--timings")) {
        std::printf("timings: EGL %.1f ms, compile %.1f ms, draw %.1f ms, read-back %.1f ms, "
                    "PNG %.1f ms\n",
                    eglMs, compileMs, drawMs, readMs, pngMs);
    }

    cli::printWarnings(request.warnings, "render");
    std::printf("shadelab: rendered %s at %dx%d in %lld ms on %s (GL %d.%d core) -> %s\n",
                scene::printableWord(request.scene.name).c_str(), request.size.width,
                request.size.height, static_cast<long long>(elapsed.count()),
                context.info().renderer.c_str(), context.info().majorVersion,
                context.info().minorVersion, scene::escapeControls(output).c_str());
    return 0;
}

} // namespace shadelab::app
