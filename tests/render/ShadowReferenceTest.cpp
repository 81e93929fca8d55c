// SPDX-License-Identifier: MIT
// The CPU reference's exact shadow rays (no GL): the BVH finds what a loop over every triangle
// finds, and a shadowed pixel is exactly the pixel without that light's term.

#include <random>

#include <gtest/gtest.h>

#include "ShadowScenes.h"
#include "reference/ReferenceRenderer.h"
#include "reference/TriangleBvh.h"
#include "scene/SceneLoader.h"

namespace shadelab::testing {
namespace {

using glm::dvec3;

TEST(ShadowReference, TheBvhFindsWhatEveryTriangleFinds) {
    std::mt19937 random(7);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    const auto point = [&] { return dvec3(unit(random), unit(random), unit(random)) * 5.0; };
    std::vector<reference::WorldTriangle> soup;
    for (int i = 0; i < 3000; ++i) {
        const dvec3 c = point();
        soup.push_back({c, c + 0.3 * dvec3(unit(random), unit(random), unit(random)),
                        c + 0.3 * dvec3(unit(random), unit(random), unit(random))});
    }
    const reference::TriangleBvh bvh(soup);
    int hits = 0;
    for (int r = 0; r < 2000; ++r) {
        const dvec3 origin = point(), direction = glm::normalize(point());
        const double tMax = 2.0 + 4.0 * (unit(random) + 1.0);
        bool brute = false;
        for (const reference::WorldTriangle& triangle : soup) {
            double t = 0.0;
            dvec3 b;
            brute = brute || (reference::intersectTriangle(origin, direction, triangle, t, b) &&
                              t > 1e-9 && t < tMax);
        }
        ASSERT_EQ(bvh.anyHit(origin, direction, 1e-9, tMax), brute) << "ray " << r;
        hits += brute ? 1 : 0;
    }
    EXPECT_GT(hits, 200); // both answers occur
    EXPECT_LT(hits, 1800);
}

scene::Scene withLightCasting(const std::string& text, bool casts) {
    scene::Scene scene = scene::parseScene(text, "shadow.json", ".");
    scene::Light light = scene.lights.lights()[0];
    light.castsShadows = casts;
    scene.lights.set(0, light);
    return scene;
}

// Where the reference says a light is blocked, the pixel is what the scene gives without
// that light; everywhere else it is the unshadowed pixel. Both kinds must occur.
void expectBlockedMeansUnlit(const std::string& text) {
    const scene::ImageSize size{96, 72};
    const reference::ReferenceImage shadowed =
        reference::renderReference(withLightCasting(text, true), size);
    const reference::ReferenceImage lit =
        reference::renderReference(withLightCasting(text, false), size);
    scene::Scene darkScene = withLightCasting(text, false);
    scene::Light off = darkScene.lights.lights()[0];
    off.enabled = false;
    darkScene.lights.set(0, off);
    const reference::ReferenceImage dark = reference::renderReference(darkScene, size);
    int blocked = 0, open = 0;
    for (int y = 0; y < size.height; ++y) {
        for (int x = 0; x < size.width; ++x) {
            const bool isBlocked = shadowed.shadowed[static_cast<std::size_t>(y * size.width + x)];
            const io::Rgba expected = isBlocked ? dark.image.at(x, y) : lit.image.at(x, y);
            ASSERT_EQ(shadowed.image.at(x, y), expected) << x << ", " << y;
            (isBlocked ? blocked : open) += 1;
            EXPECT_EQ(lit.shadowed[static_cast<std::size_t>(y * size.width + x)], 0);
        }
    }
    EXPECT_GT(blocked, 200);
    EXPECT_GT(open, 200);
}

TEST(ShadowReference, ABlockedLightGivesNothingInPhongShading) {
    expectBlockedMeansUnlit(sunOverPlane(R"({"model": "phong", "rd": 0.7, "ra": 0.3})"));
    expectBlockedMeansUnlit(spotSphereOverSphere(R"({"model": "blinn", "rd": 0.6})"));
    expectBlockedMeansUnlit(pointAmongFourSpheres(R"({"model": "lambert"})"));
}

// The sphere that casts no shadow leaves the floor behind it lit; its neighbours do not.
TEST(ShadowReference, AnObjectThatCastsNoShadowBlocksNothing) {
    scene::Scene scene =
        scene::parseScene(pointAmongFourSpheres(R"({"model": "lambert"})"), "four.json", ".");
    const scene::ImageSize size{128, 96};
    const reference::ReferenceImage image = reference::renderReference(scene, size);
    const auto floorBlocked = [&](const glm::vec3& at) {
        const scene::CameraState camera =
            scene::computeCameraState(scene.camera.desc(), size.aspectRatio());
        const glm::vec4 clip = camera.projection * camera.view * glm::vec4(at, 1.0f);
        const int x = static_cast<int>((clip.x / clip.w + 1.0f) * 0.5f * size.width);
        const int y = static_cast<int>((1.0f - clip.y / clip.w) * 0.5f * size.height);
        EXPECT_EQ(image.objectAt(x, y), 0) << "the floor at " << at.x << ", " << at.z;
        return image.shadowed[static_cast<std::size_t>(y * size.width + x)] != 0;
    };
    EXPECT_TRUE(floorBlocked({4.0f, -1.0f, 0.0f}));   // behind east
    EXPECT_TRUE(floorBlocked({-4.0f, -1.0f, 0.0f}));  // behind west
    EXPECT_FALSE(floorBlocked({0.0f, -1.0f, -5.5f})); // behind north, which casts none
}

} // namespace
} // namespace shadelab::testing
