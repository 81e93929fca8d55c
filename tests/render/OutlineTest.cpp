// SPDX-License-Identifier: MIT
// The viewer's selection (issue 31, point 5): a band around the silhouette, which leaves every
// pixel of the object itself as the renderer drew it, instead of a wireframe over its shading.

#include <cmath>
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

#include "GlTestEnvironment.h"
#include "io/PngFile.h"
#include "render/OverlayPass.h"
#include "render/Renderer.h"
#include "scene/SceneLoader.h"

namespace shadelab {
namespace {

TEST(Outline, ABandJustOutsideTheSilhouetteAndNothingOverTheObject) {
    testing::glContext();
    const scene::Scene scene =
        scene::parseScene(R"({"camera": {"eye": [0, 0, 6], "target": [0, 0, 0]},
        "lights": [{"type": "directional", "direction": [0, 0, -1]}],
        "objects": [{"name": "ball", "mesh": "sphere", "material": {"model": "lambert", "rd": 0.8}}]})",
                          "outline.json", ".");
    const int width = 128, height = 96;
    render::Renderer renderer;
    render::FramebufferTarget target(width, height, 1, true); // the viewer's outline needs one
    renderer.render(scene, target, 0.0);
    const io::Image plain = target.readBack();
    render::OverlayPass overlay(renderer.meshes());
    target.bind();
    const scene::Frame& frame = renderer.lastFrame();
    overlay.drawOutline(scene.objects[0].mesh, frame.camera.projection * frame.camera.view,
                        frame.world[0], {1.0f, 0.5f, 0.0f}, 2.0f);
    const io::Image outlined = target.readBack();
    if (const char* dir = std::getenv("SHADELAB_OUTLINE_PNG")) {
        io::writePng(std::string(dir) + "/outline.png", outlined);
    }
    const auto at = [&](const io::Image& image, int x, int y) {
        const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 4;
        return image.bytes()[i] + image.bytes()[i + 1] + image.bytes()[i + 2];
    };
    int band = 0, object = 0;
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            const bool onObject = at(plain, x, y) > 0; // the background is black
            object += onObject ? 1 : 0;
            const bool changed = at(plain, x, y) != at(outlined, x, y);
            if (onObject) {
                EXPECT_FALSE(changed) << "the outline covers the object at " << x << "," << y;
                continue;
            }
            if (!changed) {
                continue;
            }
            ++band;
            // Every outlined pixel lies within 3 pixels of the object.
            bool near = false;
            for (int dy = -3; dy <= 3 && !near; ++dy) {
                for (int dx = -3; dx <= 3 && !near; ++dx) {
                    const int u = x + dx, v = y + dy;
                    near = u >= 0 && v >= 0 && u < width && v < height && at(plain, u, v) > 0;
                }
            }
            EXPECT_TRUE(near) << "outlined far from the object at " << x << "," << y;
        }
    }
    // A disc of radius R has a perimeter of 2 pi R: a 2-pixel band holds about 4 pi R pixels.
    const double radius = std::sqrt(object / 3.14159265);
    EXPECT_GT(band, 3.0 * 3.14159265 * radius);
    EXPECT_LT(band, 6.0 * 3.14159265 * radius);
}

} // namespace
} // namespace shadelab
