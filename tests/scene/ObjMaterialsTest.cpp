// SPDX-License-Identifier: MIT
// OBJ models with their materials and groups, in the scene loader (issue 21, point 2): the
// parts become pickable child objects named OBJECT/PART, the .mtl maps onto the parameter
// table, "materials": "file" | "scene" chooses, every file the model names stays inside its
// folder, what mainstream loaders read past is a warning, and "builtin:" names a built-in OBJ.
// The files are scripts/make-obj-models.py's (tests/data/obj-models).

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "lighting/Registry.h"
#include "scene/SceneEdits.h"
#include "scene/SceneLoader.h"
#include "scene/SceneWriter.h"

namespace shadelab::scene {
namespace {

const std::filesystem::path models = SHADELAB_OBJ_MODELS_DIR;

Scene load(const std::string& mesh, const std::string& rest = R"(, "material": {"rd": 0.5})") {
    return parseScene(R"({"camera": {"eye": [0, 0, 3], "target": [0, 0, 0]},
                          "objects": [{"name": "panel", "mesh": )" +
                          mesh + rest + "}]}",
                      "m.json", models);
}

std::string errorOf(const std::string& mesh, const std::string& rest = "") {
    try {
        load(mesh, rest);
    } catch (const SceneError& error) {
        return error.what();
    }
    return "loaded";
}

TEST(ObjMaterials, TwoMaterialsBecomeTwoNamedPartsWithTheFilesMaterials) {
    const Scene scene = load(R"({"file": "two-materials.obj"})", "");
    ASSERT_EQ(scene.objects.size(), 3u);
    const Object& group = scene.objects[0];
    EXPECT_EQ(group.mesh, nullptr) << "a model of parts is their group";
    EXPECT_FALSE(group.filePart);
    const Object& left = scene.objects[1];
    const Object& right = scene.objects[2];
    EXPECT_EQ(left.name, "panel/left");
    EXPECT_EQ(right.name, "panel/right");
    EXPECT_EQ(left.parent, 0);
    EXPECT_TRUE(left.filePart && right.filePart);
    EXPECT_EQ(left.meshLabel, "two-materials.obj: left");
    EXPECT_EQ(left.mesh->triangleCount(), 2u);
    // paint: Kd -> rd, Ka -> ra, Ks -> rs, Ns -> h; the model is the default (phong).
    EXPECT_EQ(scene.materialOf(left).rd, glm::vec3(0.8f, 0.25f, 0.2f));
    EXPECT_EQ(scene.materialOf(left).ra, glm::vec3(0.1f, 0.05f, 0.05f));
    EXPECT_EQ(scene.materialOf(left).rs, glm::vec3(0.4f));
    EXPECT_EQ(scene.materialOf(left).h, 24.0f);
    EXPECT_EQ(scene.materialOf(left).model, lighting::defaultModel());
    EXPECT_EQ(scene.surfaceOf(left).texture.texture, nullptr);
    // tiles: map_Kd with no Kd, so rd is 1 and the texture shows as it is.
    ASSERT_NE(scene.surfaceOf(right).texture.texture, nullptr);
    EXPECT_EQ(scene.surfaceOf(right).texture.texture->image.width(), 16);
    EXPECT_EQ(scene.materialOf(right).rd, glm::vec3(1.0f));
    EXPECT_EQ(scene.materialOf(right).h, 8.0f);
    EXPECT_EQ(scene.objectIndex("panel/right"), 2);
    EXPECT_TRUE(scene.meshWarnings.empty()) << scene.meshWarnings[0];
}

TEST(ObjMaterials, TheObjectsMaterialIsTheBaseAndTheSceneChoiceIgnoresTheFile) {
    const Scene based =
        load(R"({"file": "two-materials.obj"})",
             R"(, "material": {"model": "blinn", "shading": "gouraud", "rd": 0.3})");
    EXPECT_EQ(based.materialOf(1).model, *lighting::findModel("blinn"));
    EXPECT_EQ(based.materialOf(1).shading, lighting::Shading::Gouraud);
    EXPECT_EQ(based.materialOf(1).rd, glm::vec3(0.8f, 0.25f, 0.2f));
    const Scene scene = load(R"({"file": "two-materials.obj", "materials": "scene"})",
                             R"(, "material": {"rd": 0.3})");
    ASSERT_EQ(scene.objects.size(), 3u) << "the parts stay, each pickable";
    for (std::size_t i = 1; i < 3; ++i) {
        EXPECT_EQ(scene.materialOf(i).rd, glm::vec3(0.3f));
        EXPECT_EQ(scene.surfaceOf(i).texture.texture, nullptr);
    }
    EXPECT_NE(
        errorOf(R"({"file": "two-materials.obj", "materials": "scene"})").find("add \"material\""),
        std::string::npos);
}

TEST(ObjMaterials, IllumZeroIsConstantAndOneIsLambert) {
    const Scene scene = load(R"({"file": "illum.obj"})", "");
    EXPECT_EQ(scene.materialOf(1).model, *lighting::findModel("constant"));
    EXPECT_EQ(scene.materialOf(2).model, *lighting::findModel("lambert"));
}

TEST(ObjMaterials, GroupsWithoutMaterialsAreNamedPartsWithTheScenesMaterial) {
    const Scene scene = load(R"({"file": "groups.obj"})");
    ASSERT_EQ(scene.objects.size(), 3u);
    EXPECT_EQ(scene.objects[1].name, "panel/top");
    EXPECT_EQ(scene.objects[2].name, "panel/bottom");
    EXPECT_EQ(scene.materialOf(2).rd, glm::vec3(0.5f));
    EXPECT_NE(errorOf(R"({"file": "groups.obj", "materials": "file"})", R"(, "material": {})")
                  .find("materials: the model names no material library"),
              std::string::npos);
}

TEST(ObjMaterials, WhatMainstreamLoadersReadPastIsAWarning) {
    const Scene missing = load(R"({"file": "missing-mtl.obj"})");
    ASSERT_EQ(missing.meshWarnings.size(), 1u);
    EXPECT_NE(missing.meshWarnings[0].find("line 2: material library 'nowhere.mtl' is not in "
                                           "the model's folder"),
              std::string::npos)
        << missing.meshWarnings[0];
    const Scene undefined = load(R"({"file": "undefined-usemtl.obj"})");
    ASSERT_EQ(undefined.meshWarnings.size(), 1u);
    EXPECT_NE(undefined.meshWarnings[0].find("usemtl 'lacquer' is in none"), std::string::npos);
    EXPECT_EQ(undefined.materialOf(2).rd, glm::vec3(0.5f));
    const Scene unused = load(R"({"file": "unused-maps.obj"})");
    ASSERT_EQ(unused.meshWarnings.size(), 1u); // d 0.5 is drawn, so only the two maps are said
    EXPECT_NE(unused.meshWarnings[0].find("has map_Ka, disp, which shadelab does not draw yet"),
              std::string::npos)
        << unused.meshWarnings[0];
}

TEST(ObjMaterials, DOrTrBelowOneIsABlendedPart) {
    const Scene glass = load(R"({"file": "glass.obj"})");
    EXPECT_TRUE(glass.meshWarnings.empty());
    ASSERT_EQ(glass.objects.size(), 3u);
    const lighting::Material& clear = glass.materialOf(1);  // d 0.25
    const lighting::Material& smoked = glass.materialOf(2); // Tr 0.5: d = 1 - Tr
    EXPECT_EQ(clear.opacity, 0.25f);
    EXPECT_EQ(clear.alphaMode, lighting::AlphaMode::Blend);
    EXPECT_EQ(smoked.opacity, 0.5f);
    EXPECT_EQ(smoked.alphaMode, lighting::AlphaMode::Blend);
    // d 1 (or no d) leaves the scene material's mode: the crate-like parts stay opaque.
    const Scene paint = load(R"({"file": "two-materials.obj"})");
    for (const scene::Object& part : paint.objects) {
        EXPECT_EQ(paint.materialOf(part).alphaMode, lighting::AlphaMode::Opaque) << part.name;
    }
}

TEST(ObjMaterials, RefusedFilesAndBadValuesAreOneLocatedError) {
    const std::string escape = errorOf(R"({"file": "escape.obj"})");
    EXPECT_EQ(escape.rfind("m.json:2:", 0), 0u) << escape;
    EXPECT_NE(escape.find("objects[0].mesh.file: mesh file "), std::string::npos) << escape;
    EXPECT_NE(escape.find("material library '../escape.mtl' lies outside the model's folder"),
              std::string::npos)
        << escape;
    EXPECT_NE(errorOf(R"({"file": "absolute.obj"})")
                  .find("material library '/dev/zero' is an absolute path"),
              std::string::npos);
    const std::string bad = errorOf(R"({"file": "bad-kd.obj"})");
    EXPECT_NE(bad.find("material library 'bad-kd.mtl', material 'bad' (line 2): 'Kd' -0.5 is "
                       "out of range for rd, which must be each >= 0"),
              std::string::npos)
        << bad;
    for (const std::string& message : {escape, bad}) {
        EXPECT_EQ(message.find('\n'), std::string::npos);
    }
}

TEST(ObjMaterials, BuiltinNamesABuiltinModelFromAnyFolder) {
    const Scene scene = load(R"({"file": "builtin:models/crate.obj"})", "");
    ASSERT_EQ(scene.objects.size(), 3u);
    EXPECT_EQ(scene.objects[1].name, "panel/sides");
    ASSERT_NE(scene.surfaceOf(1).texture.texture, nullptr);
    EXPECT_EQ(scene.objects[2].name, "panel/lid");
    EXPECT_EQ(scene.materialOf(2).h, 90.0f);
    const std::string wrong = errorOf(R"({"file": "builtin:models/crat.obj"})");
    EXPECT_NE(wrong.find("is not a built-in file; did you mean 'builtin:models/crate.obj'?"),
              std::string::npos)
        << wrong;
}

TEST(ObjMaterials, SavingSkipsThePartsAndKeepsTheFilesMaterials) {
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("shadelab-save-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    for (const char* name : {"two-materials.obj", "two-materials.mtl", "checker.png"}) {
        std::filesystem::copy_file(models / name, dir / name,
                                   std::filesystem::copy_options::overwrite_existing);
    }
    std::ofstream(dir / "s.json") << R"({"camera": {"eye": [0, 0, 3], "target": [0, 0, 0]},
        "objects": [{"name": "panel", "mesh": {"file": "two-materials.obj"}},
                    {"name": "ball", "mesh": "sphere", "material": {}}]})";
    Scene scene = loadSceneFile(dir / "s.json");
    ASSERT_EQ(scene.objects.size(), 4u);
    scene::ownSurface(scene, 3).params.rd = glm::vec3(0.9f, 0.1f, 0.2f);
    const nlohmann::json saved = nlohmann::json::parse(sceneToJson(scene));
    ASSERT_EQ(saved["objects"].size(), 2u);
    EXPECT_FALSE(saved["objects"][0].contains("children"));
    EXPECT_FALSE(saved["objects"][0].contains("material"))
        << "the file's materials stay the file's";
    EXPECT_EQ(saved["objects"][1]["material"]["rd"], nlohmann::json::array({0.9, 0.1, 0.2}));
    const Scene back = parseScene(sceneToJson(scene), "saved.json", ".");
    ASSERT_EQ(back.objects.size(), 4u);
    EXPECT_EQ(back.materialOf(2).rd, glm::vec3(1.0f));
    EXPECT_EQ(back.materialOf(3).rd, glm::vec3(0.9f, 0.1f, 0.2f));
    std::filesystem::remove_all(dir);
}

} // namespace
} // namespace shadelab::scene
