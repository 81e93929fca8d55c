// SPDX-License-Identifier: MIT
// A texture's "filter", "anisotropy" and "wrap", and a material's maps: read onto the
// material, defaults when absent, and one located line for each mistake (ErrorTestSupport.h).

#include <gtest/gtest.h>

#include "ErrorTestSupport.h"

namespace shadelab::scene {
namespace {

std::string withTexture(const std::string& texture) {
    return R"({"camera": {"eye": [0, 0, 5], "target": [0, 0, 0]},
"objects": [{"mesh": "plane", "material": {"texture": )" +
           texture + "}}]}";
}

Sampling samplingOf(const std::string& texture) {
    const Scene scene = parseScene(withTexture(texture), "t.json", ".");
    return scene.surfaceOf(0).texture.sampling;
}

TEST(TextureSampling, DefaultsAreTrilinearAndRepeat) {
    const Sampling s = samplingOf(R"({"checker": {}})");
    EXPECT_EQ(s.filter, TextureFilter::Trilinear);
    EXPECT_EQ(s.wrap, TextureWrap::Repeat);
    EXPECT_EQ(s, Sampling{});
}

TEST(TextureSampling, EveryFilterAndWrapIsRead) {
    const std::pair<const char*, TextureFilter> filters[] = {
        {"nearest", TextureFilter::Nearest},
        {"linear", TextureFilter::Linear},
        {"trilinear", TextureFilter::Trilinear},
        {"anisotropic", TextureFilter::Anisotropic}};
    for (const auto& [name, filter] : filters) {
        EXPECT_EQ(samplingOf(std::string(R"({"checker": {}, "filter": ")") + name + "\"}").filter,
                  filter);
        EXPECT_STREQ(filterName(filter), name);
    }
    const std::pair<const char*, TextureWrap> wraps[] = {{"repeat", TextureWrap::Repeat},
                                                         {"clamp", TextureWrap::Clamp},
                                                         {"mirror", TextureWrap::Mirror}};
    for (const auto& [name, wrap] : wraps) {
        EXPECT_EQ(samplingOf(std::string(R"({"checker": {}, "wrap": ")") + name + "\"}").wrap,
                  wrap);
        EXPECT_STREQ(wrapName(wrap), name);
    }
    const Sampling aniso =
        samplingOf(R"({"checker": {}, "filter": "anisotropic", "anisotropy": 4})");
    EXPECT_EQ(aniso.anisotropy, 4.0f);
}

TEST(TextureSampling, AnUnknownFilterSuggestsTheClosest) {
    const std::string text = withTexture(R"({"checker": {}, "filter": "trilinaer"})");
    expectError(text, at(text, "\"trilinaer\""), "objects[0].material.texture.filter",
                {"unknown filter 'trilinaer'", "did you mean 'trilinear'"});
}

TEST(TextureSampling, AnUnknownWrapSuggestsTheClosest) {
    const std::string text = withTexture(R"({"checker": {}, "wrap": "mirrored"})");
    expectError(text, at(text, "\"mirrored\""), "objects[0].material.texture.wrap",
                {"unknown wrap 'mirrored'", "did you mean 'mirror'"});
}

TEST(TextureSampling, AnisotropyNeedsTheAnisotropicFilter) {
    const std::string text = withTexture(R"({"checker": {}, "anisotropy": 8})");
    expectError(text, at(text, "8}"), "objects[0].material.texture.anisotropy",
                {"needs \"filter\": \"anisotropic\""});
}

TEST(TextureSampling, AnisotropyAboveSixteenIsOutOfRange) {
    const std::string text =
        withTexture(R"({"checker": {}, "filter": "anisotropic", "anisotropy": 32})");
    expectError(text, at(text, "32"), "objects[0].material.texture.anisotropy", {"32"});
}

TEST(TextureSampling, ATextureNeedsExactlyOneSource) {
    const std::string text = withTexture(R"({"filter": "nearest"})");
    expectError(text, at(text, "{\"filter\""), "objects[0].material.texture",
                {"exactly one of \"file\" or \"checker\""});
}

std::string withMaterial(const std::string& material) {
    return R"({"camera": {"eye": [0, 0, 5], "target": [0, 0, 0]},
"objects": [{"mesh": "plane", "material": )" +
           material + "}]}";
}

TEST(MaterialMaps, EveryMapIsReadWithItsOwnSamplingAndTheMaterialsUvScale) {
    const Scene scene = parseScene(withMaterial(R"({
      "normalMap": {"checker": {}, "filter": "nearest"}, "specularMap": {"checker": {}},
      "roughnessMap": {"checker": {}, "wrap": "clamp"}, "occlusionMap": {"checker": {}},
      "emissiveMap": {"checker": {}}, "uvScale": [3, 2], "normalStrength": 0.5})"),
                                   "t.json", ".");
    const Object& object = scene.objects.at(0);
    const SurfaceMaps& maps = scene.surfaceOf(object).maps;
    ASSERT_TRUE(maps.normal && maps.specular && maps.roughness && maps.occlusion && maps.emissive);
    EXPECT_FALSE(scene.surfaceOf(object).texture);
    EXPECT_EQ(maps.normal.sampling.filter, TextureFilter::Nearest);
    EXPECT_EQ(maps.roughness.sampling.wrap, TextureWrap::Clamp);
    EXPECT_EQ(maps.specular.sampling, Sampling{});
    for (const SurfaceTexture* map :
         {&maps.normal, &maps.specular, &maps.roughness, &maps.occlusion, &maps.emissive}) {
        EXPECT_EQ(map->uvScale, glm::vec2(3.0f, 2.0f));
    }
    EXPECT_EQ(scene.materialOf(object).normalStrength, 0.5f);
    // An emissive map shows as it is: emissive defaults to 1 beside it, as rd does beside a
    // texture; without one it is 0, and a material without maps has none.
    EXPECT_EQ(scene.materialOf(object).emissive, glm::vec3(1.0f));
}

TEST(MaterialMaps, EmissiveIsZeroWithoutAMapAndKeptWhenGiven) {
    const Scene plain = parseScene(withMaterial("{}"), "t.json", ".");
    EXPECT_EQ(plain.materialOf(0).emissive, glm::vec3(0.0f));
    EXPECT_FALSE(plain.surfaceOf(0).maps.any());
    const Scene given =
        parseScene(withMaterial(R"({"emissiveMap": {"checker": {}}, "emissive": [0.5, 0.25, 0]})"),
                   "t.json", ".");
    EXPECT_EQ(given.materialOf(0).emissive, glm::vec3(0.5f, 0.25f, 0.0f));
}

TEST(MaterialMaps, ANamedMaterialCarriesItsMaps) {
    const Scene scene = parseScene(R"({"camera": {"eye": [0, 0, 5], "target": [0, 0, 0]},
      "materials": {"bumpy": {"normalMap": {"checker": {}}}},
      "objects": [{"mesh": "plane", "material": "bumpy"}]})",
                                   "t.json", ".");
    EXPECT_TRUE(scene.surfaceOf(0).maps.normal);
}

TEST(MaterialMaps, AMisspeltMapSuggestsTheKey) {
    const std::string text = withMaterial(R"({"normalmap": {"checker": {}}})");
    expectError(text, at(text, "\"normalmap\""), "objects[0].material.normalmap",
                {"did you mean 'normalMap'"});
}

TEST(MaterialMaps, AMapIsATextureWithItsErrors) {
    const std::string text =
        withMaterial(R"({"roughnessMap": {"checker": {}, "filter": "cubic"}})");
    expectError(text, at(text, "\"cubic\""), "objects[0].material.roughnessMap.filter",
                {"unknown filter 'cubic'"});
}

TEST(MaterialMaps, NormalStrengthIsRangeChecked) {
    const std::string text = withMaterial(R"({"normalStrength": 9})");
    expectError(text, at(text, "9}"), "objects[0].material.normalStrength", {"in [0, 8]"});
}

} // namespace
} // namespace shadelab::scene
