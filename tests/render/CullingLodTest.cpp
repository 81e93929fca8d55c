// SPDX-License-Identifier: MIT
// Culling and level of detail: the maths on its own (no context), then what the Renderer
// draws with it. Culling must drop only what cannot be seen, LOD must depend on the view alone
// and grow coarser with distance, and neither may change a full-detail picture.

#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "GlTestEnvironment.h"
#include "geometry/Meshes.h"
#include "render/ClosedMeshes.h"
#include "render/Lod.h"
#include "render/LodMeshes.h"
#include "render/ViewFrustum.h"

namespace shadelab {
namespace {

using render::BoundingSphere;

glm::mat4 projection() {
    return glm::perspective(glm::radians(60.0f), 16.0f / 9.0f, 0.1f, 100.0f);
}

// The camera at the origin, looking down -z.
render::ViewFrustum frustum() {
    return render::ViewFrustum(projection());
}

TEST(Culling, SpheresInsideAreKeptAndOutsideAreCulled) {
    const render::ViewFrustum f = frustum();
    EXPECT_TRUE(f.intersects({{0, 0, -10}, 1}));
    EXPECT_TRUE(f.intersects({{0, 0, -99}, 0.5f})) << "just before the far plane";
    EXPECT_FALSE(f.intersects({{0, 0, 10}, 1})) << "behind the camera";
    EXPECT_FALSE(f.intersects({{0, 0, -102}, 1})) << "beyond the far plane";
    EXPECT_FALSE(f.intersects({{100, 0, -10}, 1})) << "far to the right";
    EXPECT_FALSE(f.intersects({{0, -30, -10}, 1})) << "far below";
    // tan(30 deg) * 10 = 5.77 is the top edge at z = -10: a sphere across it is kept.
    EXPECT_TRUE(f.intersects({{0, 6.3f, -10}, 1}));
    EXPECT_FALSE(f.intersects({{0, 7.5f, -10}, 1}));
}

TEST(Culling, PlanesComeFromProjectionTimesView) {
    // The camera moved to z = 20 and turned round: what was in front is now behind.
    const glm::mat4 view =
        glm::lookAt(glm::vec3(0, 0, 20), glm::vec3(0, 0, 40), glm::vec3(0, 1, 0));
    const render::ViewFrustum f(projection() * view);
    EXPECT_FALSE(f.intersects({{0, 0, -10}, 1}));
    EXPECT_TRUE(f.intersects({{0, 0, 30}, 1}));
}

TEST(Culling, WorldSpheresContainTheTransformedMesh) {
    const geometry::MeshData sphere = geometry::makeSphere();
    const BoundingSphere local = render::boundingSphere(sphere);
    EXPECT_NEAR(local.radius, 1.0f, 1e-4f);
    const glm::mat4 m = glm::scale(glm::translate(glm::mat4(1.0f), {3, 0, 0}), {1, 4, 2});
    const BoundingSphere world = render::transformSphere(local, m);
    EXPECT_NEAR(world.centre.x, 3.0f, 1e-4f);
    for (const geometry::Vertex& v : sphere.vertices) {
        const glm::vec3 p(m * glm::vec4(v.position, 1.0f));
        EXPECT_LE(glm::length(p - world.centre), world.radius + 1e-4f);
    }
}

// The unit sphere's levels and their measured distances over the radius 1, as the renderer
// keeps them.
std::vector<float> sphereErrors() {
    const auto levels = render::coarserLevels("sphere 48x31");
    return render::relativeLevelErrors(geometry::makeSphere(), levels, 1.0f);
}

int levelAt(const std::vector<float>& errors, const BoundingSphere& s, const glm::mat4& p) {
    std::vector<float> pixels;
    for (const float e : errors) {
        pixels.push_back(e * render::nearestRadiusPixels(s, glm::vec3(0), p, 720));
    }
    return render::chooseLevel(pixels);
}

TEST(Lod, TheLevelIsReproducibleAndGrowsCoarserWithDistance) {
    const glm::mat4 p = projection();
    const std::vector<float> errors = sphereErrors();
    int previous = 0;
    for (float distance = 2.0f; distance < 2000.0f; distance *= 1.1f) {
        const BoundingSphere s{{0, 0, -distance}, 1};
        const int level = levelAt(errors, s, p);
        EXPECT_EQ(level, levelAt(errors, s, p)) << "the same view gives the same level";
        EXPECT_GE(level, previous) << "at distance " << distance;
        previous = level;
    }
    EXPECT_EQ(previous, 3) << "far away, the coarsest level";
    EXPECT_EQ(levelAt(errors, {{0, 0, -2}, 1}, p), 0);
    EXPECT_EQ(levelAt(errors, {{0, 0, -0.5f}, 1}, p), 0)
        << "a camera inside the sphere sees it at full detail";
    EXPECT_EQ(render::chooseLevel(std::vector<float>{0.0f}), 0) << "a mesh without levels";
}

// The bound itself: the chosen level's distance from full detail projects under half a pixel,
// and the next coarser level's would not.
TEST(Lod, TheChosenLevelStraysLessThanHalfAPixel) {
    const glm::mat4 p = projection();
    const std::vector<float> errors = sphereErrors();
    ASSERT_EQ(errors.size(), 4u);
    EXPECT_EQ(errors[0], 0.0f);
    for (std::size_t k = 1; k < errors.size(); ++k) {
        EXPECT_GT(errors[k], errors[k - 1]) << "level " << k << " is coarser";
    }
    // Level 1 is the 24x15 sphere: its faces' centres sink below the unit sphere by about the
    // sagitta of its longest chord, 1 - cos(a / 2) for the equator's 2 pi / 24 and the
    // stacks' pi / 15, and no point strays farther than a diagonal's half angle would.
    const double equator = 2.0 * std::numbers::pi / 24, stack = std::numbers::pi / 15;
    EXPECT_GE(errors[1], 1.0 - std::cos(std::max(equator, stack) / 2.0));
    EXPECT_LT(errors[1], 1.0 - std::cos(std::hypot(equator, stack)));
    for (float distance = 2.0f; distance < 2000.0f; distance *= 1.3f) {
        const BoundingSphere s{{0, 0, -distance}, 1};
        const float radiusPixels = render::nearestRadiusPixels(s, glm::vec3(0), p, 720);
        const auto level = static_cast<std::size_t>(levelAt(errors, s, p));
        if (level > 0) {
            EXPECT_LT(errors[level] * radiusPixels, render::maxLodErrorPixels);
        }
        if (level + 1 < errors.size()) {
            EXPECT_GE(errors[level + 1] * radiusPixels, render::maxLodErrorPixels);
        }
    }
}

TEST(Lod, ProjectedSizeIgnoresTheAspectRatio) {
    const BoundingSphere s{{0, 0, -10}, 1};
    const glm::mat4 wide = glm::perspective(glm::radians(60.0f), 3.0f, 0.1f, 100.0f);
    const glm::mat4 tall = glm::perspective(glm::radians(60.0f), 0.5f, 0.1f, 100.0f);
    EXPECT_FLOAT_EQ(render::projectedRadiusPixels(s, glm::vec3(0), wide, 720),
                    render::projectedRadiusPixels(s, glm::vec3(0), tall, 720));
}

TEST(Lod, ProceduralMeshesHaveCoarserLevels) {
    for (const char* label : {"sphere 48x31", "icosphere 3", "torus 48x24 0.75/0.25", "tree seed 7",
                              "bush seed 3", "teapot 8"}) {
        const auto levels = render::coarserLevels(label);
        ASSERT_GE(levels.size(), 1u) << label;
        ASSERT_LE(levels.size(), 3u) << label;
        std::size_t previous = 0;
        if (std::string(label) == "sphere 48x31") {
            previous = geometry::makeSphere().triangleCount();
        }
        for (const auto& level : levels) {
            if (previous != 0) {
                EXPECT_LT(level->triangleCount(), previous) << label;
            }
            previous = level->triangleCount();
        }
    }
    EXPECT_TRUE(render::coarserLevels("plane").empty());
    EXPECT_TRUE(render::coarserLevels("cube").empty());
    EXPECT_TRUE(render::coarserLevels("models/bunny.obj").empty());
    EXPECT_LT(render::coarserLevels("tree seed 7")[0]->triangleCount(),
              geometry::makeTree({.seed = 7}).triangleCount());
}

// Spheres in a row along -z from the camera, and as many behind it.
scene::Scene rowOfSpheres(int inView, int behind) {
    scene::Scene scene = testing::builtin("four-spheres");
    const scene::Object model = scene.objects[0];
    scene.objects.clear();
    for (int i = 0; i < inView + behind; ++i) {
        scene::Object o = model;
        const float z =
            i < inView ? -3.0f - 4.0f * static_cast<float>(i) : 3.0f + 4.0f * static_cast<float>(i);
        o.transform = scene::Transform();
        o.transform.then<scene::Translate>(glm::vec3(0.0f, 0.0f, z));
        scene.objects.push_back(o);
    }
    scene.camera.setDesc({.eye = {0, 0, 0}, .target = {0, 0, -1}, .far = 500.0f});
    return scene;
}

TEST(RendererCulling, OnlyWhatIsInViewIsDrawn) {
    testing::glContext();
    render::Renderer renderer;
    scene::Scene scene = rowOfSpheres(5, 7);
    render::FramebufferTarget target(64, 48);
    renderer.render(scene, target);
    const render::FrameStats& s = renderer.lastFrameStats();
    EXPECT_EQ(s.objects, 12u);
    EXPECT_EQ(s.culled, 7u);
    EXPECT_EQ(s.drawCalls, 5u);
    EXPECT_EQ(s.triangles, 5u * geometry::makeSphere().triangleCount()) << "LOD is off by default";
    EXPECT_EQ(s.programSwitches, 1u);

    renderer.setOptions({.naive = true});
    renderer.render(scene, target);
    EXPECT_EQ(renderer.lastFrameStats().drawCalls, 12u);
    EXPECT_EQ(renderer.lastFrameStats().culled, 0u);
    EXPECT_EQ(renderer.lastFrameStats().programSwitches, 12u);
}

TEST(RendererCulling, LevelOfDetailDrawsFewerTrianglesFarAway) {
    testing::glContext();
    render::Renderer renderer;
    renderer.setOptions({.levelOfDetail = true});
    scene::Scene scene = rowOfSpheres(30, 0);
    render::FramebufferTarget target(320, 180);
    renderer.render(scene, target);
    const std::size_t first = renderer.lastFrameStats().triangles;
    EXPECT_LT(first, 30u * geometry::makeSphere().triangleCount() / 4);
    renderer.render(scene, target);
    EXPECT_EQ(renderer.lastFrameStats().triangles, first) << "the same view, the same choice";
}

TEST(RendererCulling, CullingAndSortingChangeNoPixel) {
    testing::glContext();
    render::Renderer optimised, naive;
    // Back faces too: at a silhouette a back face may win a pixel's depth test by a hair.
    optimised.setOptions({.cullBackFaces = false});
    naive.setOptions({.naive = true});
    scene::Scene a = testing::builtin("bench-forest");
    scene::Scene b = testing::builtin("bench-forest");
    const io::Image fast = render::renderOffscreen(optimised, a, {160, 90});
    EXPECT_GT(optimised.lastFrameStats().culled, 0u);
    const io::Image slow = render::renderOffscreen(naive, b, {160, 90});
    EXPECT_EQ(fast.bytes(), slow.bytes());
}

TEST(RendererCulling, BackFacesOfClosedSolidsChangeNoInteriorPixel) {
    testing::glContext();
    render::Renderer culled, twoSided;
    twoSided.setOptions({.cullBackFaces = false});
    scene::Scene a = testing::builtin("bench-forest");
    scene::Scene b = testing::builtin("bench-forest");
    const io::Image one = render::renderOffscreen(culled, a, {160, 90});
    const io::Image two = render::renderOffscreen(twoSided, b, {160, 90});
    std::size_t differing = 0;
    for (int y = 0; y < one.height(); ++y) {
        for (int x = 0; x < one.width(); ++x) {
            differing += one.at(x, y) != two.at(x, y) ? 1 : 0;
        }
    }
    // Only silhouette pixels may differ, and few of them.
    EXPECT_LE(differing, static_cast<std::size_t>(one.width() * one.height() / 200));
}

TEST(ClosedMeshes, OnlySolidsWithoutHolesAreClosed) {
    EXPECT_TRUE(render::isClosedMesh("sphere 48x31"));
    EXPECT_TRUE(render::isClosedMesh("tree seed 7"));
    EXPECT_TRUE(render::isClosedMesh("cylinder 32"));
    EXPECT_FALSE(render::isClosedMesh("cylinder 32 open"));
    EXPECT_FALSE(render::isClosedMesh("plane"));
    EXPECT_FALSE(render::isClosedMesh("teapot 8"));
    EXPECT_FALSE(render::isClosedMesh("models/bunny.obj"));
}

} // namespace
} // namespace shadelab
