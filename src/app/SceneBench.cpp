// SPDX-License-Identifier: MIT
#include "app/SceneBench.h"

#include <cstdint>
#include <cstdio>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <epoxy/gl.h>

#include "app/BenchSupport.h"
#include "platform/HeadlessContext.h"
#include "render/Renderer.h"
#include "scene/SceneLoader.h"

namespace shadelab::app {
namespace {

void printStats(const char* label, const render::FrameStats& s) {
    std::printf("%-9s per frame: %zu objects, %zu culled, %zu draw calls (%zu objects instanced), "
                "%zu triangles, %zu program switches, %zu uniform + %zu buffer uploads, "
                "%zu shadow-map layers, %zu render-state changes\n",
                label, s.objects, s.culled, s.drawCalls, s.instanced, s.triangles,
                s.programSwitches, s.uniformUploads, s.bufferUploads, s.shadowLayers,
                s.stateChanges);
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

namespace {

// One way of drawing the scene, with its own scene copy, renderer (caches, subscriptions) and
// the statistics of a steady frame.
struct Path {
    std::string name;
    std::unique_ptr<scene::Scene> scene;
    std::unique_ptr<render::Renderer> renderer;
    render::FrameStats stats;
    std::optional<std::uint64_t> fragments;
    bool redrawShadows = false; // every frame draws every shadow map, to time the pass
    bool remakeSkyMaps = false; // every frame makes the environment maps again, to time that

    void frame(render::RenderTarget& target) {
        if (redrawShadows) {
            renderer->shadowPass().invalidate();
        }
        if (remakeSkyMaps) {
            renderer->environmentMaps().invalidate();
        }
        renderer->render(*scene, target);
    }
};

std::unique_ptr<Path> makePath(const std::string& name, const std::string& sceneName,
                               const render::RendererOptions& options) {
    auto path = std::make_unique<Path>();
    path->name = name;
    path->scene = std::make_unique<scene::Scene>(scene::loadScene(sceneName));
    path->renderer = std::make_unique<render::Renderer>();
    path->renderer->setOptions(options);
    return path;
}

} // namespace

void benchScene(const SceneBenchRequest& request) {
    platform::HeadlessContext context;
    const render::RendererOptions optimisedOptions{.levelOfDetail = true, .instancing = true};
    std::vector<std::unique_ptr<Path>> paths;
    paths.push_back(makePath("optimised", request.scene, optimisedOptions));
    paths.push_back(makePath("naive", request.scene, {.naive = true}));
    const scene::ImageSize size = request.size.value_or(paths[0]->scene->size);
    render::FramebufferTarget target(size.width, size.height);
    std::printf("shadelab bench: %s at %dx%d on %s (GL %s), %d repetitions\n",
                paths[0]->scene->name.c_str(), size.width, size.height,
                context.info().renderer.c_str(), context.info().version.c_str(),
                request.repetitions);

    // Where the optimised path instances, the same path without instancing runs beside it, so
    // what instancing buys is measured in the same run.
    paths[0]->frame(target);
    if (paths[0]->renderer->lastFrameStats().instanced > 0) {
        render::RendererOptions separate = optimisedOptions;
        separate.instancing = false;
        paths.push_back(makePath("separate", request.scene, separate));
    }
    // With shadows, the same frame without them, and with every map drawn again each frame:
    // the lookups' cost and the shadow pass's own, measured in the same run.
    const bool shadows = paths[0]->renderer->shadowsOn();
    if (shadows) {
        render::RendererOptions unshadowed = optimisedOptions;
        unshadowed.shadows = false;
        paths.push_back(makePath("unshadowed", request.scene, unshadowed));
        paths.push_back(makePath("redrawn", request.scene, optimisedOptions));
        paths.back()->redrawShadows = true;
    }
    // With the environment light, the same frame without it, and with its maps made again
    // every frame: the lookups' cost, and one build of the maps (the difference of the two).
    if (paths[0]->scene->environmentLightOn()) {
        paths.push_back(makePath("unlit-sky", request.scene, optimisedOptions));
        paths.back()->scene->environmentLight.reset();
        paths.push_back(makePath("sky-maps", request.scene, optimisedOptions));
        paths.back()->remakeSkyMaps = true;
    }
    // And the same path at full detail, as `render` and the resting viewer draw: what level of
    // detail buys while the camera moves (docs/performance.md).
    render::RendererOptions fullDetail = optimisedOptions;
    fullDetail.levelOfDetail = false;
    paths.push_back(makePath("full", request.scene, fullDetail));
    warmUp([&] {
        for (auto& path : paths) {
            path->frame(target);
            glFinish();
        }
    });
    for (auto& path : paths) {
        // The statistics of a steady frame: the warm-up's last frame uploaded nothing new.
        path->frame(target);
        glFinish();
        path->stats = path->renderer->lastFrameStats();
        path->fragments = fragmentInvocations([&] { path->frame(target); });
        configure(benchmark::RegisterBenchmark(path->name.c_str(),
                                               [&target, p = path.get()](benchmark::State& state) {
                                                   for (auto _ : state) {
                                                       p->frame(target);
                                                       glFinish();
                                                   }
                                               }));
    }
    MedianCollector collector;
    runBenchmarks(request.repetitions, request.minTime, collector);

    std::printf("\n");
    const double pixels = static_cast<double>(size.width) * size.height;
    for (const auto& path : paths) {
        printStats(path->name.c_str(), path->stats);
        if (path->fragments) {
            std::printf("%-9s fragment shader invocations per frame: %llu (%.2f a pixel)\n",
                        path->name.c_str(), static_cast<unsigned long long>(*path->fragments),
                        static_cast<double>(*path->fragments) / pixels);
        }
    }
    for (const auto& path : paths) {
        printTimes(path->name.c_str(), path->name, collector);
    }
    const double fast = collector.medians["optimised"], slow = collector.medians["naive"];
    const auto named = [&](const std::string& name) -> const Path* {
        for (const auto& path : paths) {
            if (path->name == name) {
                return path.get();
            }
        }
        return nullptr;
    };
    if (const Path* separatePath = named("separate")) {
        const double separate = collector.medians["separate"];
        std::printf("instancing: %zu objects in %zu calls instead of %zu, median %.1f ms against "
                    "%.1f ms, separate/instanced %.2f\n",
                    paths[0]->stats.instanced, paths[0]->stats.drawCalls,
                    separatePath->stats.drawCalls, fast, separate,
                    fast > 0 ? separate / fast : 0.0);
    }
    const double full = collector.medians["full"];
    std::printf("level of detail: %zu triangles instead of %zu, median %.1f ms against %.1f ms "
                "at full detail, full/LOD %.2f\n",
                paths[0]->stats.triangles, named("full")->stats.triangles, fast, full,
                fast > 0 ? full / fast : 0.0);
    if (shadows) {
        const double without = collector.medians["unshadowed"];
        const double redrawn = collector.medians["redrawn"];
        std::printf("shadows: a steady frame draws %zu map layers; median %.1f ms with shadows, "
                    "%.1f ms without (the lookups cost %.1f ms); every map redrawn each frame "
                    "(%zu layers) %.1f ms, so the shadow pass itself costs %.1f ms\n",
                    paths[0]->stats.shadowLayers, fast, without, fast - without,
                    named("redrawn")->stats.shadowLayers, redrawn, redrawn - fast);
    }
    std::printf("%s %dx%d: median %.1f ms, naive %.1f ms, naive/optimised %.1f\n",
                paths[0]->scene->name.c_str(), size.width, size.height, fast, slow,
                fast > 0 ? slow / fast : 0.0);
}

} // namespace shadelab::app
