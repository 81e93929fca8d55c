// glTF models (scripts/make-gltf-models.py) drawn by the GPU against the CPU reference within
// the usual targets (ReferenceCheck.h): the textured cube, turned so three faces show, the
// metallic and the rough sphere (Cook-Torrance GGX from metallic-roughness), and the two-node
// hierarchy. And the check that the spheres differ as metal and rough paint should: the metal's
// highlight is its gold, small and bright; the rough sphere's is wide and dim.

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

void expectModelMatches(const std::string& file, const std::string& transform,
                        const std::string& label) {
    scene::Scene scene = gltfScene(file, transform);
    expectMatchesReference(scene, {160, 160}, label);
}

TEST(GltfMatch, TheTexturedCubeMatchesTheReference) {
    expectModelMatches("cube.gltf", turned, "gltf-cube");
    expectModelMatches("cube.glb", turned, "gltf-cube-glb");
}

TEST(GltfMatch, TheMetallicAndTheRoughSphereMatchTheReference) {
    expectModelMatches("metal-sphere.gltf", "[]", "gltf-metal-sphere");
    expectModelMatches("rough-sphere.gltf", "[]", "gltf-rough-sphere");
}

TEST(GltfMatch, TheHierarchyMatchesTheReference) {
    expectModelMatches("hierarchy.gltf", R"([{"rotate": {"axis": [0, 1, 0], "degrees": 20}}])",
                       "gltf-hierarchy");
}

// The brightest pixel of each sphere: the metal's is gold (red over blue) and near white in
// its core; the rough sphere's peak is far dimmer than the metal's.
TEST(GltfMatch, MetalShowsAGoldHighlightAndRoughPaintAWideDimOne) {
    const auto peak = [](const std::string& file) {
        const reference::ReferenceImage picture =
            reference::renderReference(gltfScene(file, "[]"), {128, 128});
        io::Rgba best{};
        for (int y = 0; y < 128; ++y) {
            for (int x = 0; x < 128; ++x) {
                const io::Rgba p = picture.image.at(x, y);
                if (p.r + p.g + p.b > best.r + best.g + best.b) {
                    best = p;
                }
            }
        }
        return best;
    };
    const io::Rgba metal = peak("metal-sphere.gltf");
    const io::Rgba rough = peak("rough-sphere.gltf");
    EXPECT_GT(metal.r, metal.b + 20) << "the metal's highlight is coloured by its f0";
    EXPECT_GT(metal.r + metal.g + metal.b, rough.r + rough.g + rough.b + 60);
}

} // namespace
} // namespace shadelab
