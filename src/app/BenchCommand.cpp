// SPDX-License-Identifier: MIT
// shadelab bench [--models | --scene NAME|FILE] [--naive] [--size WxH] [--repetitions N]
//                [--min-time S]
//
// Google Benchmark times whole frames (draw + glFinish) into a 1920x1080 offscreen target.
// The engine's frame and a bare-GL frame of the same scene are timed side by side in one run,
// with their repetitions randomly interleaved so machine noise hits both alike; the medians
// and their ratio are what to report.

#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include <epoxy/gl.h>

#include "app/BenchSupport.h"
#include "app/Commands.h"
#include "app/RawGlFrame.h"
#include "app/SceneBench.h"
#include "cli/Arguments.h"
#include "lighting/Registry.h"
#include "platform/HeadlessContext.h"
#include "render/Renderer.h"
#include "scene/SceneLoader.h"

namespace shadelab::app {
namespace {

const char* benchHelp =
    "usage: shadelab bench [--models | --scene NAME|FILE] [--naive] [--size WxH]\n"
    "                      [--repetitions N] [--min-time SECONDS]\n"
    "\n"
    "Times the four-spheres frame (draw + glFinish) at 1920x1080 with Google Benchmark:\n"
    "the engine's Renderer beside a minimal raw-GL loop drawing the same triangles with the\n"
    "same shader, and prints both medians and the ratio engine/raw (goal: <= 1.05).\n"
    "  --models        instead, a table of median ms per lighting model x shading mode\n"
    "  --scene S       instead, scene S (a built-in name or a file) at its own size: the\n"
    "                  optimised renderer (culling, LOD, sorting) beside the naive one, with\n"
    "                  draw calls, triangles, program switches and uploads per frame\n"
    "  --naive         the engine of the four-spheres bench draws the naive way\n"
    "  --size WxH      frame size; default 1920x1080, or the scene's own with --scene\n"
    "  --repetitions N repetitions per benchmark; default 9\n"
    "  --min-time S    minimum seconds per repetition; default 0.3\n";

} // namespace

int benchCommand(const Args& args) {
    const cli::Arguments parsed("bench", args,
                                {{"--models", "", false},
                                 {"--size", "", true},
                                 {"--repetitions", "", true},
                                 {"--min-time", "", true},
                                 {"--scene", "", true},
                                 {"--naive", "", false}},
                                0);
    if (parsed.wantsHelp()) {
        std::fputs(benchHelp, stdout);
        return 0;
    }
    // Google Benchmark computes a median only from two repetitions or more.
    const double repetitionsValue =
        cli::parseNumber(parsed.value("--repetitions").value_or("9"), "--repetitions");
    const double minTime =
        cli::parseNumber(parsed.value("--min-time").value_or("0.3"), "--min-time");
    if (repetitionsValue < 2 || repetitionsValue > 1000 ||
        repetitionsValue != static_cast<int>(repetitionsValue)) {
        throw cli::UsageError("bench: --repetitions must be a whole number from 2 to 1000");
    }
    if (minTime <= 0 || minTime > 60) {
        throw cli::UsageError("bench: --min-time must be more than 0 and at most 60 seconds");
    }
    const int repetitions = static_cast<int>(repetitionsValue);
    if (const auto sceneName = parsed.value("--scene")) {
        if (parsed.has("--models")) {
            throw cli::UsageError(
                "bench: --scene and --models are two different benches; give one");
        }
        std::optional<scene::ImageSize> sceneSize;
        if (const auto text = parsed.value("--size")) {
            sceneSize = cli::parseSize(*text, "--size");
        }
        benchScene({*sceneName, sceneSize, repetitions, minTime});
        return 0;
    }
    const scene::ImageSize size =
        cli::parseSize(parsed.value("--size").value_or("1920x1080"), "--size");

    platform::HeadlessContext context;
    render::Renderer renderer;
    renderer.setOptions({.naive = parsed.has("--naive")});
    render::FramebufferTarget target(size.width, size.height);
    std::printf("shadelab bench: four-spheres at %dx%d on %s (GL %s), %d repetitions\n", size.width,
                size.height, context.info().renderer.c_str(), context.info().version.c_str(),
                repetitions);
    MedianCollector collector;

    if (parsed.has("--models")) {
        std::vector<std::unique_ptr<scene::Scene>> scenes; // alive until the run ends
        for (const lighting::ModelInfo& model : lighting::models()) {
            for (lighting::Shading shading : lighting::allShadings) {
                auto scene =
                    std::make_unique<scene::Scene>(scene::loadBuiltinScene("four-spheres"));
                scene->overrideModel(*lighting::findModel(model.name));
                scene->overrideShading(shading);
                scene::Scene* s = scene.get();
                warmUp([&] {
                    renderer.render(*s, target);
                    glFinish();
                });
                const std::string name =
                    std::string(model.name) + "/" + std::string(lighting::shadingName(shading));
                configure(
                    benchmark::RegisterBenchmark(name.c_str(), [&, s](benchmark::State& state) {
                        for (auto _ : state) {
                            renderer.render(*s, target);
                            glFinish();
                        }
                    }));
                scenes.push_back(std::move(scene));
            }
        }
        runBenchmarks(repetitions, minTime, collector);
        std::printf("\nmedian ms per frame (coefficient of variation), four-spheres %dx%d (%s)\n\n",
                    size.width, size.height, context.info().renderer.c_str());
        std::printf("| model | flat | gouraud | phong |\n|---|---:|---:|---:|\n");
        for (const lighting::ModelInfo& model : lighting::models()) {
            std::printf("| %s |", std::string(model.name).c_str());
            for (lighting::Shading shading : lighting::allShadings) {
                const std::string name =
                    std::string(model.name) + "/" + std::string(lighting::shadingName(shading));
                std::printf(" %.2f (%.0f%%) |", collector.medians[name],
                            100.0 * collector.variation[name]);
            }
            std::printf("\n");
        }
        return 0;
    }

    scene::Scene engineScene = scene::loadBuiltinScene("four-spheres");
    const scene::Scene rawScene = scene::loadBuiltinScene("four-spheres");
    RawGlFrame raw(rawScene, size.width, size.height);
    warmUp([&] {
        renderer.render(engineScene, target);
        glFinish();
        raw.draw();
    });
    configure(benchmark::RegisterBenchmark("engine", [&](benchmark::State& state) {
        for (auto _ : state) {
            renderer.render(engineScene, target);
            glFinish();
        }
    }));
    configure(benchmark::RegisterBenchmark("raw-gl", [&](benchmark::State& state) {
        for (auto _ : state) {
            raw.draw();
        }
    }));
    runBenchmarks(repetitions, minTime, collector);
    const double engine = collector.medians["engine"], bare = collector.medians["raw-gl"];
    std::printf("\nmedian frame: engine %.3f ms, raw GL %.3f ms, ratio engine/raw %.3f "
                "(goal <= 1.05)\n",
                engine, bare, bare > 0 ? engine / bare : 0.0);
    return 0;
}

} // namespace shadelab::app
