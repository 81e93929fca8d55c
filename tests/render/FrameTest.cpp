// SPDX-License-Identifier: MIT
// The renderer only reads the scene: what a frame derives from it (the camera at the target's
// aspect ratio, the world matrices, the lights that objects carry) is the frame object, which
// the pick pass and the overlay read too, and every pass draws the one cache of GPU meshes.

#include <gtest/gtest.h>

#include "GlTestEnvironment.h"
#include "render/OverlayPass.h"
#include "render/PickPass.h"
#include "render/Teaching.h"
#include "scene/Frame.h"
#include "scene/SceneLoader.h"

namespace shadelab {
namespace {

// A light carried by a spinning cube, seen through a 16:9 camera.
scene::Scene carriedLight() {
    return scene::parseScene(R"({
      "camera": {"eye": [0, 2, 6], "target": [0, 0, 0]},
      "lights": [{"type": "point", "attachedTo": "carrier", "position": [0, 1.5, 0]}],
      "objects": [
        {"name": "carrier", "mesh": "cube", "material": {},
         "transform": [{"spin": {"axis": [0, 0, 1], "degreesPerSecond": 45}},
                       {"translate": [1.5, 0, 0]}, {"scale": 0.3}]},
        {"name": "ground", "mesh": "plane", "material": {}, "transform": [{"translate": [0, -1, 0]}]},
        {"name": "ball", "mesh": "sphere", "material": {}}]
    })",
                             "carried-light", ".");
}

TEST(Frame, RenderingLeavesTheSceneAsItWas) {
    testing::glContext();
    render::Renderer renderer;
    const scene::Scene scene = carriedLight();
    const float aspectBefore = scene.camera.aspectRatio();
    const scene::CameraState cameraBefore = scene.camera.state();
    const std::vector<scene::Light> lightsBefore = scene.lights.lights();

    render::FramebufferTarget portrait(48, 96);
    renderer.render(scene, portrait, 2.0); // a const scene: this compiles only if it reads

    EXPECT_EQ(scene.camera.aspectRatio(), aspectBefore);
    EXPECT_EQ(scene.camera.state().projection, cameraBefore.projection);
    EXPECT_EQ(scene.lights.lights(), lightsBefore) << "the carried light stays where it was";

    const scene::Frame& frame = renderer.lastFrame();
    EXPECT_FLOAT_EQ(frame.aspectRatio, 0.5f);
    EXPECT_EQ(frame.camera.projection,
              scene::computeCameraState(scene.camera.desc(), 0.5f).projection);
    ASSERT_EQ(frame.world.size(), scene.objects.size());
    EXPECT_EQ(frame.world, scene.worldMatrices(2.0));
    ASSERT_TRUE(frame.hasAttachedLights);
    const scene::Light placed = scene::placedOnObject(scene.lights.lights()[0], frame.world[0]);
    EXPECT_EQ(frame.lights.lights[0].position, placed.position);
    EXPECT_GT(glm::length(frame.lights.lights[0].position - lightsBefore[0].position), 0.1f)
        << "at t = 2 the carrier has turned 90 degrees, and its light with it";
}

TEST(Frame, TheFrameIsTheSameWhoeverMakesIt) {
    const scene::Scene scene = carriedLight();
    const scene::Frame a = scene::frameOf(scene, 1.5f, 3.0);
    const scene::Frame b = scene::frameOf(scene, 1.5f, 3.0);
    EXPECT_EQ(a.world, b.world);
    EXPECT_EQ(a.lights.lights, b.lights.lights);
    EXPECT_EQ(a.camera.view, b.camera.view);
}

TEST(Frame, ThePickPassAndTheOverlayDrawTheRenderersMeshes) {
    testing::glContext();
    render::Renderer renderer;
    const scene::Scene scene = carriedLight();
    const scene::ImageSize size{96, 64};
    render::FramebufferTarget target(size.width, size.height);
    renderer.render(scene, target, 1.0);
    const std::size_t meshes = renderer.meshes()->size();
    EXPECT_EQ(meshes, 3u) << "cube, plane and sphere, once each";

    render::PickPass pick(renderer.meshes());
    pick.draw(scene, renderer.lastFrame(), size);
    EXPECT_EQ(renderer.meshes()->size(), meshes) << "picking uploads no mesh of its own";
    const std::optional<render::PickHit> hit = pick.at(size.width / 2, size.height / 2);
    ASSERT_TRUE(hit);
    EXPECT_EQ(scene.objects[static_cast<std::size_t>(hit->index)].name, "ball");

    render::OverlayPass overlay(renderer.meshes());
    target.bind();
    const scene::Frame& frame = renderer.lastFrame();
    overlay.drawOutline(scene.objects[2].mesh, frame.camera.projection * frame.camera.view,
                        frame.world[2], {1.0f, 0.5f, 0.1f});
    EXPECT_EQ(renderer.meshes()->size(), meshes) << "the outline uploads no mesh of its own";
}

TEST(Frame, APickWithAFrameOfAnotherSceneIsRefused) {
    testing::glContext();
    const scene::Scene scene = carriedLight();
    const scene::Scene other = testing::builtin("four-spheres");
    render::PickPass pick;
    EXPECT_THROW(pick.draw(scene, scene::frameOf(other, 1.0f, 0.0), {32, 32}), std::logic_error);
}

// The teaching mistakes are asked about in one place: drawRules.
TEST(Frame, EachMistakeChangesOnlyItsOwnRule) {
    render::RendererOptions options;
    options.instancing = true;
    const render::DrawRules none = render::drawRules(options, {});
    EXPECT_TRUE(none.depthTest);
    EXPECT_TRUE(none.cullBackFaces);
    EXPECT_TRUE(none.instancing);
    EXPECT_EQ(none.layout, render::VertexLayout::Correct);
    EXPECT_EQ(none.variant, render::ShaderVariant{});

    const render::DrawRules a = render::drawRules(options, {.depthTestDisabled = true});
    EXPECT_FALSE(a.depthTest);
    EXPECT_FALSE(a.cullBackFaces) << "the back faces showing is the lesson";
    EXPECT_FALSE(a.instancing);

    const render::DrawRules c = render::drawRules(options, {.normalOffsetThreeBytes = true});
    EXPECT_TRUE(c.depthTest);
    EXPECT_EQ(c.layout, render::VertexLayout::NormalOffsetThreeBytes);
    EXPECT_FALSE(c.instancing) << "the figures show one draw per object";

    const render::DrawRules b = render::drawRules(options, {.normalsByModelMatrixW1 = true});
    EXPECT_TRUE(b.variant.normalsByModelMatrixW1);
    EXPECT_FALSE(b.variant.specularWithoutFacingGuard);
    const render::DrawRules d = render::drawRules(options, {.specularWithoutFacingGuard = true});
    EXPECT_TRUE(d.variant.specularWithoutFacingGuard);
    EXPECT_EQ(d.layout, render::VertexLayout::Correct);
}

} // namespace
} // namespace shadelab
