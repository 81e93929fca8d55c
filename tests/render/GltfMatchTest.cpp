// SPDX-License-Identifier: MIT
// glTF models (scripts/make-gltf-models.py) drawn by the GPU against the CPU reference within
// the usual targets (ReferenceCheck.h): the textured cube, turned so three faces show, the
// metallic and the rough sphere (Cook-Torrance GGX from metallic-roughness), and the two-node
// hierarchy. And the check that the spheres differ as metal and rough paint should: the metal's
// highlight is its gold, small and bright; the rough sphere's is wide and dim.

#include <algorithm>
#include <string>

#include <gtest/gtest.h>

#include "GlTestEnvironment.h"
#include "ReferenceCheck.h"
#include "reference/ReferenceRenderer.h"
#include "scene/SceneLoader.h"

namespace shadelab {
namespace {

using testing::expectMatchesReference;

scene::Scene gltfScene(const std::string& file, const std::string& transform) {
    return scene::parseScene(R"({
      "camera": {"eye": [0, 0, 4], "target": [0, 0, 0], "fovY": 45},
      "ambient": 0.2,
      "lights": [{"type": "point", "position": [2, 3, 4]}],
      "objects": [{"name": "model", "mesh": {"file": ")" +
                                 file + R"("}, "transform": )" + transform + R"(}]
    })",
                             "gltf.json", SHADELAB_GLTF_MODELS_DIR);
}

const char* turned = R"([{"rotate": {"axis": [1, 0, 0], "degrees": 25}},
                         {"rotate": {"axis": [0, 1, 0], "degrees": 35}}, {"scale": 0.9}])";

// Textures are compared magnified, where the reference's bilinear lookup is what the GPU does
// (reference/TextureSampling.h): at 256 pixels the cube's faces span 120 to 150 pixels, and the
// foreshortened top about 60 in depth, so every texel covers 4 pixels or more (at 160 the top's
// 2.3 left a line of its checker edges 14/255 apart).
void expectModelMatches(const std::string& file, const std::string& transform,
                        const std::string& label, int size = 160) {
    scene::Scene scene = gltfScene(file, transform);
    expectMatchesReference(scene, {size, size}, label);
}

TEST(GltfMatch, TheTexturedCubeMatchesTheReference) {
    expectModelMatches("cube.gltf", turned, "gltf-cube", 256);
    expectModelMatches("cube.glb", turned, "gltf-cube-glb", 256);
}

TEST(GltfMatch, TheMetallicAndTheRoughSphereMatchTheReference) {
    expectModelMatches("metal-sphere.gltf", "[]", "gltf-metal-sphere");
    expectModelMatches("rough-sphere.gltf", "[]", "gltf-rough-sphere");
}

TEST(GltfMatch, TheHierarchyMatchesTheReference) {
    expectModelMatches("hierarchy.gltf", R"([{"rotate": {"axis": [0, 1, 0], "degrees": 20}}])",
                       "gltf-hierarchy");
}

// What metal and rough paint look like, in the reference's picture: the metal (f0 = its gold,
// m = 0.35^2) has a small white-hot highlight inside a gold halo (green about 0.78 of red); the
// rough paint (f0 = 0.04, m = 0.9^2) has no pixel near white and stays red (green a quarter
// of red) everywhere.
TEST(GltfMatch, MetalShowsAWhiteHighlightInAGoldHaloAndRoughPaintNone) {
    struct Look {
        int white = 0;    // every channel over 200
        int lit = 0;      // red over 100, not white
        double green = 0; // the mean green / red over those
    };
    const auto look = [](const std::string& file) {
        const reference::ReferenceImage picture =
            reference::renderReference(gltfScene(file, "[]"), {128, 128});
        Look out;
        for (int y = 0; y < 128; ++y) {
            for (int x = 0; x < 128; ++x) {
                const io::Rgba p = picture.image.at(x, y);
                if (std::min({p.r, p.g, p.b}) > 200) {
                    ++out.white;
                } else if (p.r > 100) {
                    ++out.lit;
                    out.green += static_cast<double>(p.g) / p.r;
                }
            }
        }
        out.green /= std::max(out.lit, 1);
        return out;
    };
    const Look metal = look("metal-sphere.gltf");
    const Look rough = look("rough-sphere.gltf");
    EXPECT_GT(metal.white, 20) << "a highlight that saturates";
    EXPECT_LT(metal.white, 600) << "and is small: about 2 % of the sphere's pixels at most";
    EXPECT_GT(metal.lit, 50);
    EXPECT_NEAR(metal.green, 0.75, 0.1) << "its halo is gold, f0's colour";
    EXPECT_EQ(rough.white, 0) << "rough paint has no sharp highlight";
    EXPECT_NEAR(rough.green, 0.27, 0.1) << "and its colour stays red";
}

} // namespace
} // namespace shadelab
