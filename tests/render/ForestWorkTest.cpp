// SPDX-License-Identifier: MIT
// Performance kept (docs/performance.md, "Performance kept"): what the forest's steady frame
// asks of GL, counted, not timed, so that a change which makes it draw more shows here even
// where the clock is too noisy to say. The ceilings are the counts of `bench --scene forest`'s
// optimised path at 1280x720 when they were set; a change that lowers a count should lower
// its ceiling with it.

#include <cstdint>

#include <epoxy/gl.h>
#include <gtest/gtest.h>

#include "GlTestEnvironment.h"
#include "scene/SceneLoader.h"

namespace shadelab::testing {
namespace {

struct Ceilings {
    std::size_t drawCalls, triangles, programSwitches, uniformUploads, bufferUploads, shadowLayers;
    std::uint64_t fragments; // fragment shader invocations, as llvmpipe counts them
};

// Set by the landing of issue 30 (docs/performance.md has the run they come from).
constexpr Ceilings forestSteadyFrame{61, 45394, 10, 175, 0, 0, 2317408};

std::uint64_t countFragments(render::Renderer& renderer, const scene::Scene& scene,
                             render::RenderTarget& target) {
    GLuint query = 0;
    glGenQueries(1, &query);
    glBeginQuery(GL_FRAGMENT_SHADER_INVOCATIONS_ARB, query);
    renderer.render(scene, target);
    glEndQuery(GL_FRAGMENT_SHADER_INVOCATIONS_ARB);
    GLuint64 count = 0;
    glGetQueryObjectui64v(query, GL_QUERY_RESULT, &count);
    glDeleteQueries(1, &query);
    return count;
}

TEST(PerformanceKept, TheForestsSteadyFrameAsksNoMoreOfGlThanItDid) {
    scene::Scene scene = scene::loadScene("forest");
    glContext();
    render::Renderer renderer;
    renderer.setOptions({.levelOfDetail = true, .instancing = true}); // the bench's optimised
    render::FramebufferTarget target(1280, 720);
    for (int i = 0; i < 3; ++i) {
        renderer.render(scene, target); // the maps, programs and uploads of the first frames
    }
    renderer.render(scene, target);
    const render::FrameStats s = renderer.lastFrameStats();
    std::printf("[ measured ] forest steady frame: %zu draw calls, %zu triangles, %zu program "
                "switches, %zu uniform + %zu buffer uploads, %zu map layers\n",
                s.drawCalls, s.triangles, s.programSwitches, s.uniformUploads, s.bufferUploads,
                s.shadowLayers);
    EXPECT_GT(s.drawCalls, 0u) << "the forest must be drawn at all";
    EXPECT_LE(s.drawCalls, forestSteadyFrame.drawCalls);
    EXPECT_LE(s.triangles, forestSteadyFrame.triangles);
    EXPECT_LE(s.programSwitches, forestSteadyFrame.programSwitches);
    EXPECT_LE(s.uniformUploads, forestSteadyFrame.uniformUploads);
    EXPECT_LE(s.bufferUploads, forestSteadyFrame.bufferUploads);
    EXPECT_LE(s.shadowLayers, forestSteadyFrame.shadowLayers);
    // The fragments the rasteriser shades: more means more overdraw or a bigger pass.
    ASSERT_TRUE(epoxy_has_gl_extension("GL_ARB_pipeline_statistics_query"))
        << "llvmpipe counts fragment shader invocations; this test needs the count";
    const std::uint64_t fragments = countFragments(renderer, scene, target);
    std::printf("[ measured ] forest steady frame: %llu fragment shader invocations\n",
                static_cast<unsigned long long>(fragments));
    EXPECT_GT(fragments, 1280u * 720u / 2) << "the sky and ground alone cover the picture";
    EXPECT_LE(fragments, forestSteadyFrame.fragments);
}

} // namespace
} // namespace shadelab::testing
