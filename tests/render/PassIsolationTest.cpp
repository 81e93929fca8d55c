// SPDX-License-Identifier: MIT
// Passes state what they need (render/Pass.h): a frame drawn after another kind of frame, or a
// pick after a frame, equals the same thing done alone in a fresh renderer. The scene is made
// so that a leak shows: the last opaque draw of an optimised frame culls back faces (a closed
// sphere, farthest from the eye, so sorted last), and an open plane is seen from behind, which
// nothing may cull. Before passes, a naive frame or a pick after it lost the plane.

#include <algorithm>
#include <vector>

#include <gtest/gtest.h>

#include "GlTestEnvironment.h"
#include "render/PickPass.h"
#include "render/Renderer.h"
#include "scene/SceneLoader.h"

namespace shadelab {
namespace {

constexpr scene::ImageSize size{96, 72};

scene::Scene planeSeenFromBehind() {
    return scene::parseScene(R"({
      "camera": {"eye": [0, -3, 4], "target": [0, 0, -2], "fovY": 60},
      "lights": [{"type": "point", "position": [0, -2, 3]}],
      "objects": [
        {"name": "plane", "mesh": "plane", "material": {"rd": 0.6}, "transform": [{"scale": 1.5}]},
        {"name": "far sphere", "mesh": "sphere", "material": {"rd": 0.6}, "transform": [{"translate": [0, 0, -6]}]}
      ]})",
                             "behind", ".");
}

render::RendererOptions naiveOptions() {
    render::RendererOptions options;
    options.naive = true;
    return options;
}

// The object id of every pixel, as a pick pass reads them.
std::vector<int> pickAll(render::PickPass& pick, const scene::Scene& scene,
                         const scene::Frame& frame) {
    pick.draw(scene, frame, size);
    std::vector<int> ids;
    for (int y = 0; y < size.height; y += 3) {
        for (int x = 0; x < size.width; x += 3) {
            const auto hit = pick.at(x, y);
            ids.push_back(hit ? hit->index : -1);
        }
    }
    return ids;
}

TEST(PassIsolation, NaiveFrameAndPickAfterAnOptimisedFrameEqualThemAlone) {
    testing::glContext();
    const scene::Scene scene = planeSeenFromBehind();

    render::Renderer shared;
    const io::Image optimised = render::renderOffscreen(shared, scene, size);
    ASSERT_GT(shared.lastFrameStats().drawCalls, 1u);
    shared.setOptions(naiveOptions());
    const io::Image naiveAfter = render::renderOffscreen(shared, scene, size);
    render::PickPass pickAfterFrames(shared.meshes());
    const std::vector<int> idsAfter = pickAll(pickAfterFrames, scene, shared.lastFrame());

    render::Renderer alone;
    alone.setOptions(naiveOptions());
    const io::Image naiveAlone = render::renderOffscreen(alone, scene, size);
    render::PickPass pickAlone(alone.meshes());
    render::Renderer framer; // only for the frame (camera, matrices) a pick reads
    const io::Image unused = render::renderOffscreen(framer, scene, size);
    const std::vector<int> idsAlone = pickAll(pickAlone, scene, framer.lastFrame());

    EXPECT_EQ(naiveAfter.bytes(), naiveAlone.bytes()) << "a naive frame after an optimised one";
    EXPECT_EQ(idsAfter, idsAlone) << "a pick after two frames";
    // The plane is really there in each, so the comparison means something.
    EXPECT_NE(std::count(idsAlone.begin(), idsAlone.end(), 0), 0) << "plane hit by the pick";
    EXPECT_EQ(optimised.bytes(), naiveAlone.bytes()) << "both ways draw the same picture";
}

TEST(PassIsolation, OptimisedFrameAfterAPickEqualsItAlone) {
    testing::glContext();
    const scene::Scene scene = planeSeenFromBehind();
    render::Renderer shared;
    render::renderOffscreen(shared, scene, size);
    render::PickPass pick(shared.meshes());
    pickAll(pick, scene, shared.lastFrame());
    const io::Image after = render::renderOffscreen(shared, scene, size);

    render::Renderer alone;
    EXPECT_EQ(after.bytes(), render::renderOffscreen(alone, scene, size).bytes());
}

// A frame whose last pass writes no depth (the sky's), between two picks of one pick pass:
// its target holds the first pick's depth, which the second must clear before it draws.
TEST(PassIsolation, APickAfterAFrameWithASkyEqualsThePickBeforeIt) {
    testing::glContext();
    scene::Scene scene = planeSeenFromBehind();
    scene.sky = scene::Sky{}; // the default gradient, drawn last with depth writes off
    render::Renderer renderer;
    render::renderOffscreen(renderer, scene, size);
    render::PickPass pick(renderer.meshes());
    const std::vector<int> before = pickAll(pick, scene, renderer.lastFrame());
    render::renderOffscreen(renderer, scene, size);
    const std::vector<int> after = pickAll(pick, scene, renderer.lastFrame());
    EXPECT_EQ(after, before) << "a pick after a frame with a sky";
    EXPECT_NE(std::count(before.begin(), before.end(), 0), 0) << "plane hit by the pick";
}

} // namespace
} // namespace shadelab
