// SPDX-License-Identifier: MIT
// A material whose model is a model file (docs/scene-format.md): the file is read beside the
// scene, its declared parameters are the material's keys with their types and ranges, and
// every mistake is one located line.

#include <fstream>

#include <gtest/gtest.h>

#include "ErrorTestSupport.h"
#include "lighting/ModelFile.h"
#include "scene/SceneEdits.h"

namespace shadelab::scene {
namespace {

const std::filesystem::path dir = SHADELAB_MODEL_FILE_DIR;

std::string sceneWith(const std::string& material) {
    return R"({"camera": {"eye": [0, 0, 5], "target": [0, 0, 0]}, "objects": [{"mesh": "sphere", "material": )" +
           material + "}]}";
}

TEST(BrdfMaterial, TheFilesParametersAreTheMaterialsKeys) {
    const Scene s = parseScene(
        sceneWith(R"({"model": "phong.brdf", "h": 40, "rd": [0.8, 0.2, 0.2], "shading": "flat"})"),
        "t.json", dir);
    const lighting::Material& m = s.materialOf(0);
    ASSERT_TRUE(m.file);
    EXPECT_EQ(m.shading, lighting::Shading::Flat);
    EXPECT_EQ(lighting::modelFileValue(m, *m.file->indexOf("h")).x, 40.0f);
    EXPECT_EQ(m.rd, glm::vec3(0.8f, 0.2f, 0.2f));
    EXPECT_EQ(lighting::modelFileValue(m, *m.file->indexOf("rs")), glm::vec3(1.0f)); // default
}

TEST(BrdfMaterial, MaterialsNamingOneFileShareIt) {
    const Scene s = parseScene(R"({"camera": {"eye": [0, 0, 5], "target": [0, 0, 0]}, "objects": [
        {"mesh": "sphere", "material": {"model": "phong.brdf"}},
        {"mesh": "cube", "material": {"model": "phong.brdf", "h": 8}}]})",
                               "t.json", dir);
    EXPECT_EQ(s.materialOf(0).file, s.materialOf(1).file);
}

TEST(BrdfMaterial, ATextureSetsTheFilesRdToOne) {
    const Scene s = parseScene(
        sceneWith(R"({"model": "lambert.brdf", "texture": {"checker": {"squares": [4, 2]}}})"),
        "t.json", dir);
    EXPECT_EQ(s.materialOf(0).rd, glm::vec3(1.0f));
    EXPECT_EQ(lighting::modelFileValue(s.materialOf(0), 0), glm::vec3(1.0f));
}

TEST(BrdfMaterial, AKeyTheFileDoesNotDeclareIsLocatedWithADidYouMean) {
    const std::string text = sceneWith(R"({"model": "phong.brdf", "hh": 40})");
    const std::string e = errorOf(text, dir);
    EXPECT_EQ(e.substr(0, e.find(' ')), "t.json:" + at(text, "\"hh\"") + ":") << e;
    EXPECT_NE(e.find("did you mean 'h'"), std::string::npos) << e;
    // A built-in model's parameter that the file lacks is no key of its material either.
    EXPECT_NE(errorOf(sceneWith(R"({"model": "lambert.brdf", "roughness": 0.2})"), dir)
                  .find("unknown key"),
              std::string::npos);
}

TEST(BrdfMaterial, AValueOutOfTheDeclaredRangeIsLocated) {
    const std::string text = sceneWith(R"({"model": "phong.brdf", "h": 600})");
    const std::string e = errorOf(text, dir);
    EXPECT_EQ(e.substr(0, e.find(' ')), "t.json:" + at(text, "600") + ":") << e;
    EXPECT_NE(e.find("512"), std::string::npos) << e;
    EXPECT_NE(errorOf(sceneWith(R"({"model": "phong.brdf", "rd": [2, 0, 0]})"), dir).find("[0, 1]"),
              std::string::npos);
}

TEST(BrdfMaterial, AMissingOrBrokenFileIsOneLine) {
    const std::string missing = errorOf(sceneWith(R"({"model": "nowhere.brdf"})"), dir);
    EXPECT_NE(missing.find("nowhere.brdf"), std::string::npos) << missing;
    EXPECT_EQ(missing.find('\n'), std::string::npos) << missing;
    // The file's own mistake names the file's line and column, not the scene's.
    const std::filesystem::path broken =
        std::filesystem::temp_directory_path() / "shadelab-broken.brdf";
    {
        std::ofstream out(broken);
        out << "analytic\n::begin parameters\nfloat h 1 512 600\n::end parameters\n";
    }
    const std::string e =
        errorOf(sceneWith(R"({"model": "shadelab-broken.brdf"})"), broken.parent_path());
    EXPECT_NE(e.find("shadelab-broken.brdf:3:15: the default 600 is outside [1, 512]"),
              std::string::npos)
        << e;
    std::filesystem::remove(broken);
}

} // namespace
} // namespace shadelab::scene
