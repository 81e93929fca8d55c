// SPDX-License-Identifier: MIT
// Materials with identity in the viewer (docs/architecture.md, "Materials"), through the
// commands the panel gives: an edit of a named material reaches every object that names it,
// an edit of one object's material makes that material its own (copy on write) and leaves the
// others alone, undo brings back both, and Ctrl+S writes exactly what the scene then holds.

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "ViewerTestSupport.h"

namespace shadelab {
namespace {

using testing::frames;
using testing::openViewer;

// four-spheres: its four spheres all name "lecture-blue".
constexpr std::size_t sphereCount = 4;

TEST(ViewerGlMaterials, ANamedEditReachesEveryUserAndAnObjectsEditOnlyItselfAndUndoRestoresBoth) {
    const std::filesystem::path dir = testing::scratchDirectory("materials-identity");
    viewer::ViewerOptions options;
    options.saveScene = dir / "saved.json";
    auto viewer = openViewer("four-spheres", options);
    const scene::Scene& scene = viewer->scene();
    ASSERT_EQ(scene.objects.size(), sphereCount);
    const scene::MaterialId blue = scene.materials.find("lecture-blue").value();
    const lighting::Material loaded = scene.materials[blue].params;

    lighting::Material warm = loaded;
    warm.rd = glm::vec3(0.8f, 0.3f, 0.1f);
    ASSERT_TRUE(viewer->apply(viewer::SetSharedMaterial{blue, warm}));
    for (std::size_t i = 0; i < sphereCount; ++i) {
        EXPECT_EQ(scene.objects[i].material, blue) << i;
        EXPECT_EQ(scene.materialOf(i).rd, warm.rd) << "sphere " << i << " names the edited one";
    }

    lighting::Material dull = warm;
    dull.h = 4.0f;
    ASSERT_TRUE(viewer->apply(viewer::SetMaterial{2, dull}));
    const scene::MaterialId own = scene.objects[2].material;
    EXPECT_NE(own, blue) << "the edited sphere has a material of its own now";
    EXPECT_FALSE(scene.materials.isNamed(own));
    EXPECT_EQ(scene.materialOf(2).h, 4.0f);
    for (const std::size_t i : {0u, 1u, 3u}) {
        EXPECT_EQ(scene.objects[i].material, blue) << i;
        EXPECT_EQ(scene.materialOf(i).h, loaded.h) << "sphere " << i << " keeps the named h";
    }
    // The named material no longer reaches the sphere that has its own.
    lighting::Material green = warm;
    green.rd = glm::vec3(0.1f, 0.7f, 0.2f);
    ASSERT_TRUE(viewer->apply(viewer::SetSharedMaterial{blue, green}));
    EXPECT_EQ(scene.materialOf(0).rd, green.rd);
    EXPECT_EQ(scene.materialOf(2).rd, warm.rd);

    // Saved: the three that name it still do, with its values; the fourth is written inline.
    ASSERT_TRUE(viewer->apply(viewer::SaveScene{}));
    frames(*viewer, 1);
    std::ifstream in(dir / "saved.json");
    const nlohmann::json saved = nlohmann::json::parse(in);
    for (const std::size_t i : {0u, 1u, 3u}) {
        EXPECT_EQ(saved["objects"][i]["material"], "lecture-blue") << i;
    }
    ASSERT_TRUE(saved["objects"][2]["material"].is_object());
    EXPECT_EQ(saved["objects"][2]["material"]["h"], 4.0);
    const nlohmann::json& named = saved["materials"]["lecture-blue"]["rd"];
    EXPECT_NEAR(named[1].get<double>(), 0.7, 1e-6) << "the named entry as the scene holds it";

    // Undo, edit by edit: the named edit, the sphere's own, the first named edit.
    ASSERT_TRUE(viewer->apply(viewer::Undo{}));
    EXPECT_EQ(scene.materialOf(0).rd, warm.rd);
    ASSERT_TRUE(viewer->apply(viewer::Undo{}));
    EXPECT_EQ(scene.objects[2].material, blue) << "the sphere names the material again";
    EXPECT_EQ(scene.materialOf(2).h, loaded.h);
    ASSERT_TRUE(viewer->apply(viewer::Undo{}));
    for (std::size_t i = 0; i < sphereCount; ++i) {
        EXPECT_EQ(scene.objects[i].material, blue) << i;
        EXPECT_EQ(scene.materialOf(i), loaded) << "sphere " << i << " as loaded";
    }
    ASSERT_TRUE(viewer->apply(viewer::Redo{}));
    ASSERT_TRUE(viewer->apply(viewer::Redo{}));
    EXPECT_EQ(scene.objects[2].material, own);
    EXPECT_EQ(scene.materialOf(2).h, 4.0f);
    EXPECT_EQ(scene.materialOf(1).rd, warm.rd);
}

// What the edits draw: the named edit recolours every sphere, the object's edit only its own.
TEST(ViewerGlMaterials, TheNamedEditShowsOnEverySphereAndTheObjectsEditOnOne) {
    auto viewer = openViewer("four-spheres");
    const scene::Scene& scene = viewer->scene();
    const scene::MaterialId blue = scene.materials.find("lecture-blue").value();
    const io::Image before = viewer->captureFrame();
    lighting::Material red = scene.materials[blue].params;
    red.rd = glm::vec3(0.9f, 0.05f, 0.05f);
    ASSERT_TRUE(viewer->apply(viewer::SetSharedMaterial{blue, red}));
    const io::Image named = viewer->captureFrame();
    lighting::Material dark = red;
    dark.rd = glm::vec3(0.02f);
    ASSERT_TRUE(viewer->apply(viewer::SetMaterial{0, dark}));
    const io::Image own = viewer->captureFrame();
    // Changed pixels by the sector of the picture they lie in, seen from the centre: the four
    // spheres lie one in each (left, right, up, down), whichever way the camera is turned.
    const auto changedPer = [](const io::Image& a, const io::Image& b) {
        std::vector<std::size_t> counts(sphereCount, 0);
        for (int y = 0; y < a.height(); ++y) {
            for (int x = 0; x < a.width(); ++x) {
                const io::Rgba p = a.at(x, y), q = b.at(x, y);
                if (std::abs(p.r - q.r) + std::abs(p.g - q.g) + std::abs(p.b - q.b) <= 6) {
                    continue;
                }
                const int dx = 2 * x - a.width(), dy = 2 * y - a.height();
                const std::size_t sector = std::abs(dx) * a.height() > std::abs(dy) * a.width()
                                               ? (dx > 0 ? 0 : 1)
                                               : (dy > 0 ? 2 : 3);
                ++counts[sector];
            }
        }
        return counts;
    };
    const std::vector<std::size_t> byNamed = changedPer(before, named);
    const std::vector<std::size_t> byOwn = changedPer(named, own);
    std::size_t sectorsChangedByOwn = 0;
    for (std::size_t k = 0; k < sphereCount; ++k) {
        std::printf("[ measured ] sector %zu: %zu pixels changed by the named edit, %zu by the "
                    "edit of one sphere\n",
                    k, byNamed[k], byOwn[k]);
        EXPECT_GT(byNamed[k], 50u) << "every sphere names the edited material";
        sectorsChangedByOwn += byOwn[k] > 0 ? 1 : 0;
        EXPECT_TRUE(byOwn[k] == 0 || byOwn[k] > 50u) << "a whole sphere or none";
    }
    EXPECT_EQ(sectorsChangedByOwn, 1u) << "the edit of one sphere's material shows on it alone";
}

} // namespace
} // namespace shadelab
