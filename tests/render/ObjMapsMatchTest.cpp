// SPDX-License-Identifier: MIT
// An OBJ model's MTL maps drawn by the GPU against the CPU reference (ReferenceCheck.h's
// targets; docs/scene-format.md, "OBJ maps"), and shown to reach the picture: the panel of
// scripts/make-obj-models.py with a height map_Bump (-bm 2) and a map_Ks on its left half, and
// map_Kd with map_d and map_Ns on its right, against the same panel and materials without the
// maps; and the strip of one quad per map (norm, a grey map_Bump, map_Ks, map_Ns, map_d from
// luminance and from alpha). Every image is magnified, where the reference's bilinear lookup
// is what the GPU does (reference/TextureSampling.h).

#include <algorithm>
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

#include "GlTestEnvironment.h"
#include "ReferenceCheck.h"
#include "render/Renderer.h"
#include "scene/SceneLoader.h"

namespace shadelab {
namespace {

using testing::expectMatchesReference;

constexpr scene::ImageSize panelSize{128, 128};

scene::Scene panelScene(const std::string& file, const std::string& transform) {
    return scene::parseScene(R"({
      "camera": {"eye": [0, 0, 2.6], "target": [0, 0, 0], "fovY": 45},
      "ambient": 0.3,
      "lights": [{"type": "point", "position": [0.5, 1, 3]}],
      "objects": [{"name": "panel", "mesh": {"file": ")" +
                                 file + R"("}, "transform": )" + transform + R"(}]
    })",
                             "maps.json", SHADELAB_OBJ_MODELS_DIR);
}

io::Image gpuImage(scene::Scene& scene, scene::ImageSize size) {
    return render::renderOffscreen(testing::sharedRenderer(), scene, size);
}

int difference(io::Rgba a, io::Rgba b) {
    return std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
}

TEST(ObjMapsMatch, ThePanelsMapsMatchTheReference) {
    scene::Scene headOn = panelScene("maps-panel.obj", "[]");
    expectMatchesReference(headOn, panelSize, "obj-maps-panel");
    scene::Scene turned =
        panelScene("maps-panel.obj", R"([{"rotate": {"axis": [0, 1, 0], "degrees": 35}}])");
    expectMatchesReference(turned, panelSize, "obj-maps-panel-turned");
}

TEST(ObjMapsMatch, TheStripOfEveryMapMatchesTheReference) {
    scene::Scene strip = panelScene("maps.obj", R"([{"scale": [2.2, 1, 1]}])");
    expectMatchesReference(strip, {256, 128}, "obj-maps-strip");
}

// The maps change the picture where they should: the bumps and the specular map shade the
// left half differently from the plain panel, and map_d's clear corners show the background
// (black) on the right while its opaque centre is lit.
TEST(ObjMapsMatch, TheMapsReachThePicture) {
    scene::Scene maps = panelScene("maps-panel.obj", "[]");
    scene::Scene plain = panelScene("plain-panel.obj", "[]");
    const io::Image withMaps = gpuImage(maps, panelSize);
    const io::Image without = gpuImage(plain, panelSize);
    int changed = 0, counted = 0;
    for (int y = 30; y < 98; ++y) {
        for (int x = 30; x < 60; ++x) {
            ++counted;
            changed += difference(withMaps.at(x, y), without.at(x, y)) > 4;
        }
    }
    EXPECT_GT(changed, counted / 3) << "the left half's bumps and specular map";
    // The right half spans x from about 64 to 102: its centre is map_d's opaque disc.
    const io::Rgba centre = withMaps.at(83, 64), corner = withMaps.at(68, 30);
    EXPECT_GT(std::max({centre.r, centre.g, centre.b}), 60) << "the disc is drawn";
    EXPECT_LE(std::max({corner.r, corner.g, corner.b}), 2) << "map_d's clear corner";
    EXPECT_GT(difference(without.at(68, 30), corner), 30) << "plain, the corner is drawn";
}

} // namespace
} // namespace shadelab
