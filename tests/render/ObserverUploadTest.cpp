// SPDX-License-Identifier: MIT
// The Observer pattern as the lecture wants it: camera and light data go to the GPU only when
// they changed, into uniform buffers that every program shares. A second frame with no
// change uploads nothing; one camera move uploads once in total, however many programs draw.

#include <gtest/gtest.h>

#include "GlTestEnvironment.h"
#include "lighting/Registry.h"
#include "scene/SceneEdits.h"

namespace shadelab {
namespace {

struct Uploads {
    std::size_t camera = 0, lights = 0;
};

Uploads totalUploads(const render::Renderer& renderer) {
    return {renderer.sharedUniforms().cameraUploads(), renderer.sharedUniforms().lightUploads()};
}

TEST(ObserverUploads, CountsFollowChangesNotFrames) {
    testing::glContext();
    render::Renderer renderer; // its own programs, so the counts start at zero
    scene::Scene scene = testing::builtin("four-spheres");
    // Two programs: two spheres use Blinn, two keep Phong.
    scene::ownSurface(scene, 0).params.model = *lighting::findModel("blinn");
    scene::ownSurface(scene, 1).params.model = *lighting::findModel("blinn");
    render::FramebufferTarget target(64, 48);

    renderer.render(scene, target);
    ASSERT_EQ(renderer.programs().builtCount(), 2u);
    const Uploads first = totalUploads(renderer);
    EXPECT_EQ(first.camera, 1u) << "the first frame uploads the camera once, for both programs";
    EXPECT_EQ(first.lights, 1u);
    EXPECT_EQ(renderer.lastFrameStats().bufferUploads, 2u);

    renderer.render(scene, target);
    const Uploads second = totalUploads(renderer);
    EXPECT_EQ(second.camera, first.camera) << "an unchanged frame must upload nothing";
    EXPECT_EQ(second.lights, first.lights);
    EXPECT_EQ(renderer.lastFrameStats().bufferUploads, 0u);

    scene.camera.lookAt({0.0f, 9.0f, 0.5f}, {0.0f, 0.0f, 0.0f});
    renderer.render(scene, target);
    renderer.render(scene, target);
    const Uploads moved = totalUploads(renderer);
    EXPECT_EQ(moved.camera, first.camera + 1) << "one move uploads once, not once per program";
    EXPECT_EQ(moved.lights, first.lights);

    scene::Light light = scene.lights.lights()[0];
    light.color = {1.0f, 0.5f, 0.5f};
    scene.lights.set(0, light);
    renderer.render(scene, target);
    EXPECT_EQ(totalUploads(renderer).lights, first.lights + 1);

    // A target of another shape changes the projection: one more upload in all.
    render::FramebufferTarget portrait(48, 64);
    renderer.render(scene, portrait);
    EXPECT_EQ(totalUploads(renderer).camera, moved.camera + 1);
}

TEST(ObserverUploads, SubscriptionTokensUnsubscribeOnDestruction) {
    scene::Camera camera;
    int calls = 0;
    {
        scene::Subscription token = camera.subscribe([&](const scene::CameraState&) { ++calls; });
        EXPECT_EQ(calls, 1) << "a new observer gets the current state at once";
        EXPECT_EQ(camera.observerCount(), 1u);
        camera.setFovY(45.0f);
        EXPECT_EQ(calls, 2);
        camera.setFovY(45.0f);
        EXPECT_EQ(calls, 2) << "no change, no notification";
    }
    EXPECT_EQ(camera.observerCount(), 0u);
    camera.setFovY(50.0f);
    EXPECT_EQ(calls, 2);
}

TEST(ObserverUploads, ATokenOutlivingItsSubjectIsHarmless) {
    scene::Subscription token;
    {
        scene::Camera camera;
        token = camera.subscribe([](const scene::CameraState&) {});
        EXPECT_TRUE(token.isActive());
    }
    EXPECT_FALSE(token.isActive());
    token.reset(); // must not touch the dead camera
}

} // namespace
} // namespace shadelab
