#include "app/SceneBench.h"

#include <cstdint>
#include <cstdio>
#include <functional>
#include <optional>

#include <epoxy/gl.h>

#include "app/BenchSupport.h"
#include "platform/HeadlessContext.h"
#include "render/Renderer.h"
#include "scene/SceneLoader.h"

namespace shadelab::app {
namespace {

void printStats(const char* label, const render::FrameStats& s) {
    std::printf("%-9s per frame: %zu objects, %zu culled, %zu draw calls (%zu objects instanced), "
                "%zu triangles, %zu program switches, %zu uniform + %zu buffer uploads\n",
                label, s.objects, s.culled, s.drawCalls, s.instanced, s.triangles,
                s.programSwitches, s.uniformUploads, s.bufferUploads);
}

void printTimes(const char* label, const std::string& name, const MedianCollector& c) {
    std::printf("%-9s median %.2f ms, p10 %.2f ms, p90 %.2f ms, CV %.0f%%\n", label,
                c.medians.at(name), c.p10.at(name), c.p90.at(name), 100.0 * c.variation.at(name));
}

// The fragment shader invocations of one frame, where the driver counts them
// (ARB_pipeline_statistics_query). Divided by the pixels, that is the frame's overdraw as the
// rasteriser sees it: llvmpipe counts the fragments its early depth test then throws away
// too, so a depth pre-pass, which shades each pixel once, raises this number (measured, see
// docs/performance.md).
std::optional<std::uint64_t> fragmentInvocations(const std::function<void()>& frame) {
    if (!epoxy_has_gl_extension("GL_ARB_pipeline_statistics_query")) {
        return std::nullopt;
    }
    GLuint query = 0;
    glGenQueries(1, &query);
    glBeginQuery(GL_FRAGMENT_SHADER_INVOCATIONS_ARB, query);
    frame();
    glEndQuery(GL_FRAGMENT_SHADER_INVOCATIONS_ARB);
    GLuint64 count = 0;
    glGetQueryObjectui64v(query, GL_QUERY_RESULT, &count);
    glDeleteQueries(1, &query);
    return count;
}

} // namespace

void benchScene(const SceneBenchRequest& request) {
    platform::HeadlessContext context;
    // Two scenes and two renderers: each path keeps its own caches and camera subscriptions.
    scene::Scene optimisedScene = scene::loadScene(request.scene);
    scene::Scene naiveScene = scene::loadScene(request.scene);
    const scene::ImageSize size = request.size.value_or(optimisedScene.size);
    render::Renderer optimised, naive;
    optimised.setOptions({.naive = false, .levelOfDetail = true, .instancing = true});
    naive.setOptions({.naive = true, .levelOfDetail = false});
    render::FramebufferTarget target(size.width, size.height);
    std::printf("shadelab bench: %s at %dx%d on %s (GL %s), %d repetitions\n",
                optimisedScene.name.c_str(), size.width, size.height,
                context.info().renderer.c_str(), context.info().version.c_str(),
                request.repetitions);

    warmUp([&] {
        optimised.render(optimisedScene, target);
        glFinish();
        naive.render(naiveScene, target);
        glFinish();
    });
    // The statistics of a steady frame: the warm-up's last frame uploaded nothing new.
    optimised.render(optimisedScene, target);
    naive.render(naiveScene, target);
    glFinish();
    const render::FrameStats optimisedStats = optimised.lastFrameStats();
    const render::FrameStats naiveStats = naive.lastFrameStats();
    const auto optimisedFragments =
        fragmentInvocations([&] { optimised.render(optimisedScene, target); });
    const auto naiveFragments = fragmentInvocations([&] { naive.render(naiveScene, target); });

    configure(benchmark::RegisterBenchmark("optimised", [&](benchmark::State& state) {
        for (auto _ : state) {
            optimised.render(optimisedScene, target);
            glFinish();
        }
    }));
    configure(benchmark::RegisterBenchmark("naive", [&](benchmark::State& state) {
        for (auto _ : state) {
            naive.render(naiveScene, target);
            glFinish();
        }
    }));
    MedianCollector collector;
    runBenchmarks(request.repetitions, request.minTime, collector);

    std::printf("\n");
    printStats("optimised", optimisedStats);
    printStats("naive", naiveStats);
    if (optimisedFragments && naiveFragments) {
        const double pixels = static_cast<double>(size.width) * size.height;
        std::printf("fragment shader invocations per frame: optimised %llu (%.2f a pixel), "
                    "naive %llu (%.2f a pixel)\n",
                    static_cast<unsigned long long>(*optimisedFragments),
                    static_cast<double>(*optimisedFragments) / pixels,
                    static_cast<unsigned long long>(*naiveFragments),
                    static_cast<double>(*naiveFragments) / pixels);
    }
    printTimes("optimised", "optimised", collector);
    printTimes("naive", "naive", collector);
    const double fast = collector.medians["optimised"], slow = collector.medians["naive"];
    std::printf("%s %dx%d: median %.1f ms, naive %.1f ms, naive/optimised %.1f\n",
                optimisedScene.name.c_str(), size.width, size.height, fast, slow,
                fast > 0 ? slow / fast : 0.0);
}

} // namespace shadelab::app
