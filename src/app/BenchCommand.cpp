// shadelab bench [--models] [--size WxH] [--repetitions N] [--min-time S]
//
// Google Benchmark times whole frames (draw + glFinish) into a 1920x1080 offscreen target.
// The engine's frame and a bare-GL frame of the same scene are timed side by side in one run,
// with their repetitions randomly interleaved so machine noise hits both alike; the medians
// and their ratio are what to report.

#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <epoxy/gl.h>

#include "app/Commands.h"
#include "app/RawGlFrame.h"
#include "cli/Arguments.h"
#include "lighting/Registry.h"
#include "platform/HeadlessContext.h"
#include "render/Renderer.h"
#include "scene/SceneLoader.h"

namespace shadelab::app {
namespace {

const char* benchHelp =
    "usage: shadelab bench [--models] [--size WxH] [--repetitions N] [--min-time SECONDS]\n"
    "\n"
    "Times the four-spheres frame (draw + glFinish) at 1920x1080 with Google Benchmark:\n"
    "the engine's Renderer beside a minimal raw-GL loop drawing the same triangles with the\n"
    "same shader, and prints both medians and the ratio engine/raw (goal: <= 1.05).\n"
    "  --models        instead, a table of median ms per lighting model x shading mode\n"
    "  --size WxH      frame size; default 1920x1080\n"
    "  --repetitions N repetitions per benchmark; default 9\n"
    "  --min-time S    minimum seconds per repetition; default 0.3\n";

// Keeps the median of every benchmark while the console reporter prints as usual.
class MedianCollector : public benchmark::ConsoleReporter {
public:
    // Plain text: the table is meant to be pasted into docs and notes.
    MedianCollector() : ConsoleReporter(OO_None) {}
    void ReportRuns(const std::vector<Run>& runs) override {
        for (const Run& run : runs) {
            if (run.run_type != Run::RT_Aggregate) {
                continue;
            }
            if (run.aggregate_name == "median") {
                medians[run.run_name.function_name] = run.GetAdjustedRealTime();
            } else if (run.aggregate_name == "cv") {
                // Google Benchmark reports the coefficient of variation as a fraction.
                variation[run.run_name.function_name] = run.real_accumulated_time;
            }
        }
        ConsoleReporter::ReportRuns(runs);
    }
    std::map<std::string, double> medians;   // milliseconds
    std::map<std::string, double> variation; // coefficient of variation, 0.05 = 5%
};

// Draws a few frames before timing starts, so that compiling the program and llvmpipe's
// first-use work (JIT of shader variants, thread start-up) fall outside every measurement.
template <typename DrawFrame> void warmUp(DrawFrame&& draw) {
    for (int i = 0; i < 5; ++i) {
        draw();
    }
}

void configure(benchmark::internal::Benchmark* b) {
    b->Unit(benchmark::kMillisecond)->UseRealTime();
}

void runBenchmarks(int repetitions, double minTime, MedianCollector& collector) {
    std::vector<std::string> flags{
        "shadelab-bench", "--benchmark_repetitions=" + std::to_string(repetitions),
        "--benchmark_min_time=" + std::to_string(minTime),
        "--benchmark_enable_random_interleaving=true", "--benchmark_report_aggregates_only=true"};
    std::vector<char*> argv;
    for (std::string& f : flags) {
        argv.push_back(f.data());
    }
    int argc = static_cast<int>(argv.size());
    benchmark::Initialize(&argc, argv.data());
    benchmark::RunSpecifiedBenchmarks(&collector);
    benchmark::ClearRegisteredBenchmarks();
}

} // namespace

int benchCommand(const Args& args) {
    const cli::Arguments parsed("bench", args,
                                {{"--models", "", false},
                                 {"--size", "", true},
                                 {"--repetitions", "", true},
                                 {"--min-time", "", true}},
                                0);
    if (parsed.wantsHelp()) {
        std::fputs(benchHelp, stdout);
        return 0;
    }
    const scene::ImageSize size =
        cli::parseSize(parsed.value("--size").value_or("1920x1080"), "--size");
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

    platform::HeadlessContext context;
    render::Renderer renderer;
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
