// SPDX-License-Identifier: MIT
// The GPU against the CPU reference for the lecture's models and modes (ReferenceCheck.h).

#include <algorithm>
#include <cstdio>

#include <gtest/gtest.h>

#include "GlTestEnvironment.h"
#include "ReferenceCheck.h"
#include "lighting/Registry.h"
#include "reference/ImageCompare.h"
#include "scene/SceneLoader.h"

namespace shadelab {
namespace {

using testing::expectMatchesReference;
constexpr scene::ImageSize testSize = testing::referenceTestSize;

class EveryModelAndShading
    : public ::testing::TestWithParam<std::tuple<lighting::ModelId, lighting::Shading>> {};

TEST_P(EveryModelAndShading, FourSpheresMatchTheReference) {
    const auto [model, shading] = GetParam();
    scene::Scene scene = testing::builtin("four-spheres");
    scene.overrideModel(model);
    scene.overrideShading(shading);
    expectMatchesReference(scene, testSize,
                           std::string(lighting::model(model).name) + "/" +
                               std::string(lighting::shadingName(shading)));
}

std::vector<lighting::ModelId> allModels() {
    std::vector<lighting::ModelId> ids;
    for (std::size_t i = 0; i < lighting::models().size(); ++i) {
        ids.push_back(static_cast<lighting::ModelId>(i));
    }
    return ids;
}

std::string
pairName(const ::testing::TestParamInfo<std::tuple<lighting::ModelId, lighting::Shading>>& info) {
    std::string name = std::string(lighting::model(std::get<0>(info.param)).name) + "_" +
                       std::string(lighting::shadingName(std::get<1>(info.param)));
    std::replace(name.begin(), name.end(), '-', '_');
    return name;
}

INSTANTIATE_TEST_SUITE_P(AllPairs, EveryModelAndShading,
                         ::testing::Combine(::testing::ValuesIn(allModels()),
                                            ::testing::ValuesIn(lighting::allShadings)),
                         pairName);

// Eight lights at once (six point lights, each with its own attenuation, two directional)
// over a sphere, a rotated cube and a scaled plane, so tangents come from three meshes.
class EightLights : public EveryModelAndShading {};

TEST_P(EightLights, MatchTheReference) {
    const auto [model, shading] = GetParam();
    scene::Scene scene = testing::builtin("eight-lights");
    ASSERT_EQ(scene.lights.lights().size(), 8u);
    scene.overrideModel(model);
    scene.overrideShading(shading);
    expectMatchesReference(scene, testSize,
                           "eight-lights " + std::string(lighting::model(model).name) + "/" +
                               std::string(lighting::shadingName(shading)));
}

INSTANTIATE_TEST_SUITE_P(AllPairs, EightLights,
                         ::testing::Combine(::testing::ValuesIn(allModels()),
                                            ::testing::ValuesIn(lighting::allShadings)),
                         pairName);

TEST(ReferenceMatch, TriangleSceneMatches) {
    scene::Scene scene = testing::builtin("triangle");
    expectMatchesReference(scene, testSize, "triangle");
}

TEST(ReferenceMatch, SrgbOutputMatches) {
    scene::Scene scene = testing::builtin("four-spheres");
    scene.colorSpace = scene::ColorSpace::Srgb;
    expectMatchesReference(scene, testSize, "four-spheres srgb");
}

TEST(ReferenceMatch, NonUniformScaleUsesTheNormalMatrix) {
    // A squashed, rotated sphere: normals transformed by the model matrix would visibly
    // disagree with the reference, which uses transpose(inverse(mat3(M))).
    scene::Scene scene = scene::parseScene(R"({
      "camera": {"eye": [0, 0, 5], "target": [0, 0, 0]},
      "lights": [{"type": "point", "position": [3, 3, 3]}],
      "objects": [{"mesh": "sphere", "material": {"h": 20},
                   "transform": [{"rotate": {"axis": [0, 0, 1], "degrees": 35}},
                                 {"scale": [1.8, 0.6, 1.0]}]}]
    })",
                                           "inline", ".");
    expectMatchesReference(scene, testSize, "non-uniform scale");
}

} // namespace
} // namespace shadelab
