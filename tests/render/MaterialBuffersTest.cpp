// SPDX-License-Identifier: MIT
// The materials on the GPU (render/MaterialBuffers.h): one MaterialBlock per material of the
// scene, uploaded when its version changes. A steady frame with several materials on one
// program uploads none of them (each program's one block once held only the last material
// drawn, so such a frame uploaded one per material); an edit of one material uploads it once;
// and what the kept buffers draw is what a fresh renderer draws.

#include <gtest/gtest.h>

#include "GlTestEnvironment.h"
#include "scene/SceneEdits.h"

namespace shadelab {
namespace {

// four-spheres with each sphere a colour of its own: four materials, one Phong program.
scene::Scene fourMaterials() {
    scene::Scene scene = testing::builtin("four-spheres");
    const glm::vec3 colours[] = {
        {0.8f, 0.2f, 0.1f}, {0.1f, 0.7f, 0.2f}, {0.2f, 0.3f, 0.9f}, {0.7f, 0.7f, 0.1f}};
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        scene::ownSurface(scene, i).params.rd = colours[i];
    }
    return scene;
}

// How many pixels of `a` and `b` (the same size) differ at all.
std::size_t differentPixels(const io::Image& a, const io::Image& b) {
    std::size_t count = 0;
    for (int y = 0; y < a.height(); ++y) {
        for (int x = 0; x < a.width(); ++x) {
            count += a.at(x, y) == b.at(x, y) ? 0 : 1;
        }
    }
    return count;
}

io::Image freshRender(const scene::Scene& scene, render::FramebufferTarget& target) {
    render::Renderer fresh;
    fresh.render(scene, target);
    return target.readBack();
}

TEST(MaterialBuffers, ASteadyFrameUploadsNoMaterialAndOneEditUploadsOne) {
    testing::glContext();
    render::Renderer renderer;
    scene::Scene scene = fourMaterials();
    render::FramebufferTarget target(96, 64);
    renderer.render(scene, target);
    ASSERT_EQ(renderer.programs().builtCount(), 1u) << "the four materials share one program";
    EXPECT_EQ(renderer.lastFrameStats().materialUploads, 4u) << "each material once";

    renderer.render(scene, target);
    EXPECT_EQ(renderer.lastFrameStats().materialUploads, 0u) << "a steady frame uploads none";
    renderer.render(scene, target);
    EXPECT_EQ(renderer.lastFrameStats().materialUploads, 0u);

    scene.materials.edit(scene.objects[2].material).params.rd = glm::vec3(0.9f);
    renderer.render(scene, target);
    EXPECT_EQ(renderer.lastFrameStats().materialUploads, 1u) << "the edited material alone";
    const io::Image kept = target.readBack();
    EXPECT_EQ(differentPixels(kept, freshRender(scene, target)), 0u)
        << "the kept buffers draw what a renderer that never saw the old values draws";
    renderer.render(scene, target);
    EXPECT_EQ(renderer.lastFrameStats().materialUploads, 0u);
}

// An undo puts an earlier copy of the table back: its versions differ from those uploaded,
// so the buffers follow; so does another scene drawn by the same renderer.
TEST(MaterialBuffers, ARestoredTableAndAnotherSceneAreUploadedAgain) {
    testing::glContext();
    render::Renderer renderer;
    scene::Scene scene = fourMaterials();
    render::FramebufferTarget target(96, 64);
    const scene::MaterialTable before = scene.materials;
    renderer.render(scene, target);
    const io::Image original = target.readBack();
    scene.materials.edit(scene.objects[0].material).params.rd = glm::vec3(0.05f);
    renderer.render(scene, target);
    EXPECT_EQ(renderer.lastFrameStats().materialUploads, 1u);

    scene.materials = before; // what undo does
    renderer.render(scene, target);
    EXPECT_EQ(renderer.lastFrameStats().materialUploads, 1u) << "the one that differs";
    EXPECT_EQ(differentPixels(target.readBack(), original), 0u);

    const scene::Scene other = testing::builtin("four-spheres");
    renderer.render(other, target);
    EXPECT_GE(renderer.lastFrameStats().materialUploads, 1u) << "its ids are its own";
    const io::Image drawn = target.readBack();
    EXPECT_EQ(differentPixels(drawn, freshRender(other, target)), 0u);
}

} // namespace
} // namespace shadelab
