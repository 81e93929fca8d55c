// SPDX-License-Identifier: MIT
// The shadow pass's own promises: instanced and hard-filtered draws match the reference too,
// so does the flashlight, and a map is drawn again only when something it shows changed.

#include <cmath>

#include <glm/trigonometric.hpp>
#include <gtest/gtest.h>

#include "GlTestEnvironment.h"
#include "ReferenceCheck.h"
#include "ShadowScenes.h"
#include "scene/SceneLoader.h"

namespace shadelab::testing {
namespace {

const std::string lambert = R"({"model": "lambert", "rd": 0.7})";

scene::Scene parsed(const std::string& text) {
    return scene::parseScene(text, "shadow.json", ".");
}

// The three spheres share mesh and material, so with instancing they are one draw; the
// floor's pixels under them must still match the exact shadows.
TEST(ShadowPass, InstancedDrawsMatchTheReference) {
    for (const char* shading : {"phong", "gouraud", "flat"}) {
        glContext(); // a renderer of its own needs the context first
        render::Renderer renderer;
        renderer.setOptions({.instancing = true});
        scene::Scene scene = parsed(sunOverPlane(
            std::string(R"({"model": "phong", "rd": 0.7, "shading": ")") + shading + "\"}"));
        const io::Image gpu = render::renderOffscreen(renderer, scene, referenceTestSize);
        EXPECT_EQ(renderer.lastFrameStats().instanced, 3u) << shading;
        const reference::Comparison c =
            reference::compareInterior(gpu, reference::renderReference(scene, referenceTestSize));
        EXPECT_GE(c.fractionWithin(), minFractionWithin2) << shading << ": " << c.summary();
        EXPECT_LE(c.maxDifference, maxAllowedDifference) << shading << ": " << c.summary();
    }
}

TEST(ShadowPass, HardFilterAndSmallMapsMatchTheReferenceOutsideTheBand) {
    for (const char* maps : {R"({"filter": "hard"})", R"({"size": 512, "radius": 3})",
                             R"({"size": 4096, "radius": 0})"}) {
        scene::Scene scene = parsed(sunOverPlane(lambert, maps));
        expectMatchesReference(scene, referenceTestSize, std::string("sun maps ") + maps);
    }
}

TEST(ShadowPass, TheFlashlightCastsShadowsFromTheEye) {
    scene::Scene scene = parsed(R"({"camera": {"eye": [1.5, 2.5, 6], "target": [0, -0.5, 0]},
"ambient": 0.1,
"lights": [{"type": "flashlight", "innerDegrees": 20, "outerDegrees": 28, "attenuation": [1, 0, 0],
            "castsShadows": true},
           {"type": "directional", "direction": [0, -1, 0], "color": 0.3}],
"objects": [{"mesh": "plane", "material": {"model": "phong"},
             "transform": [{"translate": [0, -1, 0]}, {"scale": 6}]},
            {"mesh": "sphere", "material": {"model": "phong"}, "transform": [{"scale": 0.7}]}]})");
    expectMatchesReference(scene, referenceTestSize, "flashlight");
}

// The lighting programs are compiled for the scene's shadow layout (render/ShadowLayout.h):
// one renderer, whose maps change their filter and grid from frame to frame, must draw each
// frame with the program of its own layout. Each frame is held to a fresh renderer's picture
// of the same scene, exactly (a stale grid moves edge pixels by a few levels, which the
// reference's band alone would let through), and to the reference.
TEST(ShadowPass, OneRendererFollowsTheLayoutFromFrameToFrame) {
    glContext();
    render::Renderer renderer;
    for (const char* maps : {R"({"radius": 1.5})", R"({"filter": "hard"})",
                             R"({"size": 512, "radius": 3})", R"({"radius": 1.5})"}) {
        scene::Scene scene = parsed(sunOverPlane(lambert, maps));
        const io::Image gpu = render::renderOffscreen(renderer, scene, referenceTestSize);
        render::Renderer fresh;
        const io::Image expected = render::renderOffscreen(fresh, scene, referenceTestSize);
        EXPECT_TRUE(gpu.bytes() == expected.bytes())
            << maps << ": not the fresh renderer's picture";
        const reference::Comparison c =
            reference::compareInterior(gpu, reference::renderReference(scene, referenceTestSize));
        EXPECT_GE(c.fractionWithin(), minFractionWithin2) << maps << ": " << c.summary();
        EXPECT_LE(c.maxDifference, maxAllowedDifference) << maps << ": " << c.summary();
    }
}

// A steady frame draws no map; a moved caster redraws every map; a camera move redraws the
// flashlight's map alone: the sun's is fitted to the casters, the spot's and the point
// light's to their lights.
TEST(ShadowPass, MapsAreDrawnOnlyWhenSomethingTheyShowChanged) {
    scene::Scene scene = parsed(R"({"camera": {"eye": [0, 4, 7], "target": [0, -0.5, 0]},
"lights": [{"type": "directional", "direction": [-0.5, -1, -0.3], "castsShadows": true},
           {"type": "spot", "position": [0, 6, 0], "direction": [0, -1, 0], "castsShadows": true},
           {"type": "point", "position": [2, 2, 2], "castsShadows": true}],
"objects": [{"mesh": "plane", "material": {}, "transform": [{"scale": 6}]},
            {"mesh": "sphere", "material": {}, "transform": [{"translate": [0, 1, 0]}]}]})");
    glContext();
    render::Renderer renderer;
    render::FramebufferTarget target(64, 48);
    const auto layersDrawn = [&] {
        renderer.render(scene, target);
        return renderer.lastFrameStats().shadowLayers;
    };
    EXPECT_EQ(layersDrawn(), 1u + 1u + 6u); // the first frame draws every layer
    EXPECT_EQ(layersDrawn(), 0u);           // nothing moved: no pass at all
    scene.objects[1].transform = scene::Transform();
    scene.objects[1].transform.then<scene::Translate>(glm::vec3(0.5f, 1.0f, 0.0f));
    EXPECT_EQ(layersDrawn(), 8u); // a caster moved: every map shows it
    EXPECT_EQ(layersDrawn(), 0u);
    scene::CameraDesc camera = scene.camera.desc();
    camera.eye += glm::vec3(0.0f, 0.0f, 1e-5f); // far less than a texel of the sun's map
    scene.camera.setDesc(camera);
    EXPECT_EQ(layersDrawn(), 0u) << "no map follows a camera that carries no light";

    scene::Light flashlight = scene::Light::flashlight();
    flashlight.castsShadows = true;
    scene.lights.add(flashlight);
    EXPECT_EQ(layersDrawn(), 9u); // one layer more: the texture grows, every map is drawn again
    camera.eye += glm::vec3(0.5f, 0.0f, 0.0f);
    scene.camera.setDesc(camera);
    EXPECT_EQ(layersDrawn(), 1u); // the flashlight follows the camera, no other map does
}

// The forest's sun map is drawn once: a camera orbiting the forest for 120 frames, as the
// viewer's orbit mode moves it, draws no map layer after the first frame.
TEST(ShadowPass, TheForestsMapIsDrawnOnceOverACameraOrbit) {
    scene::Scene scene = scene::loadScene("forest");
    glContext();
    render::Renderer renderer;
    renderer.setOptions({.levelOfDetail = true, .instancing = true}); // as the moving viewer
    render::FramebufferTarget target(64, 36);
    renderer.render(scene, target);
    EXPECT_EQ(renderer.lastFrameStats().shadowLayers, 1u);
    const scene::CameraDesc start = scene.camera.desc();
    const glm::vec3 offset = start.eye - start.target;
    std::size_t layers = 0;
    for (int i = 1; i <= 120; ++i) {
        const float turn = glm::radians(3.0f * static_cast<float>(i)); // a whole turn
        scene::CameraDesc camera = start;
        camera.eye =
            start.target + glm::vec3(std::cos(turn) * offset.x + std::sin(turn) * offset.z,
                                     offset.y + 0.02f * static_cast<float>(i),
                                     -std::sin(turn) * offset.x + std::cos(turn) * offset.z);
        scene.camera.setDesc(camera);
        renderer.render(scene, target);
        layers += renderer.lastFrameStats().shadowLayers;
    }
    EXPECT_EQ(layers, 0u) << "map layers drawn over the orbit";
    EXPECT_EQ(renderer.shadowPass().layersDrawn(), 1u);
}

// Shadows switched off (the viewer's X) draw exactly the scene whose lights cast none, and a
// scene without a shadow-casting light draws no map and compiles no SHADOWS program.
TEST(ShadowPass, OffMeansExactlyTheSceneWithoutShadows) {
    glContext();
    render::Renderer renderer;
    render::RendererOptions options;
    options.shadows = false;
    renderer.setOptions(options);
    scene::Scene casting = parsed(sunOverPlane(lambert));
    const io::Image off = render::renderOffscreen(renderer, casting, referenceTestSize);
    EXPECT_FALSE(renderer.shadowsOn());

    render::Renderer plain;
    scene::Scene none = parsed(sunOverPlane(lambert));
    scene::Light sun = none.lights.lights()[0];
    sun.castsShadows = false;
    none.lights.set(0, sun);
    const io::Image without = render::renderOffscreen(plain, none, referenceTestSize);
    EXPECT_FALSE(plain.shadowsOn());
    EXPECT_EQ(plain.lastFrameStats().shadowLayers, 0u);
    ASSERT_EQ(off.width(), without.width());
    for (int y = 0; y < off.height(); ++y) {
        for (int x = 0; x < off.width(); ++x) {
            ASSERT_EQ(off.at(x, y), without.at(x, y)) << x << ", " << y;
        }
    }
}

} // namespace
} // namespace shadelab::testing
