// SPDX-License-Identifier: MIT
// Hierarchies, Bezier motion and lights attached to moving objects against the CPU reference
// (ReferenceCheck.h) at several times: the renderer carries attached lights through the
// LightSet's Observer, the reference places them itself from the world matrices.

#include <gtest/gtest.h>

#include "GlTestEnvironment.h"
#include "ReferenceCheck.h"
#include "scene/SceneLoader.h"

namespace shadelab {
namespace {

using testing::expectMatchesReference;
using testing::referenceTestSize;

// A floor; a spinning group that carries a planet with a moon, the moon carrying a point
// light; a lamp on a closed Bezier path carrying a spot that points down and ahead.
scene::Scene movingLights() {
    return scene::parseScene(R"({
      "camera": {"eye": [0, 6, 5], "target": [0, 0, 0], "fovY": 55},
      "ambient": 0.1,
      "lights": [
        {"type": "point", "attachedTo": "moon", "position": [0, 1.5, 0], "color": [1, 0.8, 0.5],
         "attenuation": [1, 0, 0.3]},
        {"type": "spot", "attachedTo": "lamp", "direction": [0, -1, 0.6], "innerDegrees": 18,
         "outerDegrees": 26, "color": [0.5, 0.7, 1]}],
      "objects": [
        {"name": "floor", "mesh": "plane", "material": {"model": "lambert", "rd": 0.8},
         "transform": [{"scale": 4}]},
        {"name": "orbit", "transform": [{"spin": {"axis": [0, 1, 0], "degreesPerSecond": 40}}],
         "children": [
           {"name": "planet", "mesh": "sphere", "material": {"model": "phong", "rd": [0.3, 0.6, 0.9], "h": 30},
            "transform": [{"translate": [1.8, 0.7, 0]}, {"scale": 0.6}],
            "children": [
              {"name": "moon", "mesh": "icosphere", "material": {"model": "blinn", "rd": 0.9},
               "transform": [{"spin": {"axis": [0, 1, 0], "degreesPerSecond": 90}},
                             {"translate": [2, 0, 0]}, {"scale": 0.4}]}]}]},
        {"name": "lamp", "mesh": "cone", "material": {"model": "constant", "rd": 1},
         "transform": [{"bezier": {"points": [[-2, 2, -1], [-2, 2, 2], [2, 2, 2], [2, 2, -1],
                                              [2, 2, -3], [-2, 2, -3], [-2, 2, -1]],
                                   "period": 8, "align": true}},
                       {"scale": 0.2}]}]
    })",
                             "moving-lights", ".");
}

TEST(HierarchyMatch, AttachedLightsFollowTheirObjectsAtEveryTime) {
    scene::Scene scene = movingLights();
    for (const double t : {0.0, 1.5, 3.25, 6.0}) {
        expectMatchesReference(scene, referenceTestSize,
                               "moving-lights-t" + std::to_string(static_cast<int>(t * 100)), t);
    }
}

// Going back in time moves the lights back too: the GL path holds no stale light.
TEST(HierarchyMatch, GoingBackInTimeMovesTheLightsBack) {
    scene::Scene scene = movingLights();
    expectMatchesReference(scene, referenceTestSize, "moving-lights-late", 5.0);
    expectMatchesReference(scene, referenceTestSize, "moving-lights-early", 0.5);
}

// The lights' uniform buffer, shared by every program, counts its uploads.
std::size_t lightUploads(render::Renderer& renderer) {
    return renderer.sharedUniforms().lightUploads();
}

// The light observes its object as the flashlight observes the camera: a frame at the same
// time uploads no light, a frame in which the carriers moved uploads the lights again.
TEST(HierarchyMatch, AStillFrameUploadsNoLight) {
    scene::Scene scene = movingLights();
    render::Renderer& renderer = testing::sharedRenderer();
    render::renderOffscreen(renderer, scene, referenceTestSize, 1.0);
    const std::size_t first = lightUploads(renderer);
    render::renderOffscreen(renderer, scene, referenceTestSize, 1.0);
    EXPECT_EQ(lightUploads(renderer), first) << "nothing moved";
    render::renderOffscreen(renderer, scene, referenceTestSize, 1.5);
    EXPECT_GT(lightUploads(renderer), first) << "the moon and the lamp moved";
}

} // namespace
} // namespace shadelab
