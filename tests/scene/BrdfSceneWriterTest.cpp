// SPDX-License-Identifier: MIT
// The viewer's Ctrl+S with a model file (docs/scene-format.md, "Model files"): a material
// whose model is a file is written as that file, relative to the saved scene, with the values
// of the parameters it declares, and reads back as the same material; switching between a
// file and a built-in leaves no key the other model's loader would refuse.

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "lighting/ModelFile.h"
#include "lighting/Registry.h"
#include "scene/SceneEdits.h"
#include "scene/SceneLoader.h"
#include "scene/SceneWriter.h"

namespace shadelab::scene {
namespace {

const std::filesystem::path models = SHADELAB_MODEL_FILE_DIR;

// A scene file in a fresh folder beside a copy of the model files, in models/.
std::filesystem::path sceneFolder(const std::string& name, const std::string& material) {
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() /
        ("shadelab-brdf-writer-" + name + "-" +
         std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir / "models");
    std::filesystem::create_directories(dir / "saved");
    for (const char* file : {"phong.brdf", "lambert.brdf"}) {
        std::filesystem::copy_file(models / file, dir / "models" / file);
    }
    std::ofstream(dir / "scene.json")
        << R"({"format": 1, "camera": {"eye": [0, 0, 5], "target": [0, 0, 0]}, "lights": [{"type": "point", "position": [2, 2, 4]}], "objects": [{"mesh": "sphere", "material": )"
        << material << "}]}";
    return dir;
}

nlohmann::json savedMaterial(const std::string& text) {
    return nlohmann::json::parse(text)["objects"][0]["material"];
}

Scene saveAndLoad(const Scene& scene, const std::filesystem::path& saved, std::string* text) {
    *text = sceneToJson(scene, std::nullopt, std::nullopt, saved);
    std::ofstream(saved) << *text;
    return loadSceneFile(saved);
}

TEST(BrdfSceneWriter, AFileModelIsWrittenAsTheFileRelativeToTheSavedScene) {
    const std::filesystem::path dir =
        sceneFolder("file", R"({"model": "models/phong.brdf", "h": 40, "shading": "flat"})");
    Scene scene = loadSceneFile(dir / "scene.json");
    lighting::Material& m = scene::ownSurface(scene, 0).params;
    ASSERT_TRUE(m.file);
    // Messages name the file by a path that opens from here, not by the loader's cache key.
    EXPECT_EQ(m.file->fileName.rfind("file:", 0), std::string::npos) << m.file->fileName;
    EXPECT_TRUE(m.file->fileName.ends_with("models/phong.brdf")) << m.file->fileName;
    lighting::setModelFileValue(m, *m.file->indexOf("rd"), glm::vec3(0.8f, 0.2f, 0.1f));

    std::string text;
    const Scene back = saveAndLoad(scene, dir / "saved" / "scene.json", &text);
    const nlohmann::json written = savedMaterial(text);
    EXPECT_EQ(written["model"], "../models/phong.brdf") << text;
    EXPECT_EQ(written["h"], 40) << text;
    EXPECT_EQ(written["shading"], "flat");
    EXPECT_FALSE(written.contains("roughness")) << "a built-in row the file does not declare";
    const lighting::Material& b = back.materialOf(0);
    ASSERT_TRUE(b.file) << "read back as a built-in model";
    EXPECT_EQ(b.file->path, std::filesystem::canonical(dir / "models" / "phong.brdf"));
    EXPECT_EQ(b.fileValues, m.fileValues);
    EXPECT_EQ(b.shading, lighting::Shading::Flat);
}

TEST(BrdfSceneWriter, SwitchingBetweenAFileAndABuiltInLeavesNoStaleKey) {
    const std::filesystem::path dir =
        sceneFolder("switch", R"({"model": "phong", "roughness": 0.3, "h": 20})");
    Scene scene = loadSceneFile(dir / "scene.json");
    lighting::useModelFile(scene::ownSurface(scene, 0).params,
                           lighting::loadModelFile(dir / "models" / "lambert.brdf"));
    std::string text;
    Scene back = saveAndLoad(scene, dir / "saved" / "to-file.json", &text);
    ASSERT_TRUE(back.materialOf(0).file) << text;
    EXPECT_EQ(savedMaterial(text)["model"], "../models/lambert.brdf");
    EXPECT_FALSE(savedMaterial(text).contains("roughness")) << text;

    // And back to a built-in: the file's keys go, the built-in's rows come.
    lighting::useModelFile(scene::ownSurface(back, 0).params, nullptr);
    scene::ownSurface(back, 0).params.model = *lighting::findModel("blinn");
    const Scene again = saveAndLoad(back, dir / "saved" / "to-builtin.json", &text);
    EXPECT_FALSE(again.materialOf(0).file);
    EXPECT_EQ(savedMaterial(text)["model"], "blinn") << text;
}

} // namespace
} // namespace shadelab::scene
