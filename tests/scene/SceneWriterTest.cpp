// SPDX-License-Identifier: MIT
// sceneToJson: what the viewer saves reads back as the scene it was, and keeps what it does
// not itself rewrite (meshes, transforms, names).

#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <string>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "lighting/Registry.h"
#include "scene/SceneEdits.h"
#include "scene/SceneLoader.h"
#include "scene/SceneWriter.h"
#include "scene/loader/AssetReader.h"

namespace shadelab::scene {
namespace {

TEST(SceneWriter, ATunedSceneReadsBackAsItWas) {
    Scene scene = loadBuiltinScene("four-spheres");
    scene::ownSurface(scene, 1).params.model = *lighting::findModel("strauss");
    scene::ownSurface(scene, 1).params.smoothness = 0.7f;
    scene::ownSurface(scene, 2).params.rd = glm::vec3(0.9f, 0.1f, 0.2f);
    scene::ownSurface(scene, 3).params.shading = lighting::Shading::Flat;
    CameraDesc camera = scene.camera.desc();
    camera.eye = {1.5f, 7.0f, 0.25f};
    camera.target = {0.1f, 0.0f, -0.2f};
    camera.up = {0.0f, 0.0f, -1.0f};
    camera.fovYDegrees = 47.5f;
    scene.camera.setDesc(camera);
    scene.lights.setAmbient(glm::vec3(0.2f));

    const std::string json = sceneToJson(scene, ImageSize{320, 200});
    const Scene back = parseScene(json, "saved.json", ".");
    EXPECT_EQ(back.name, "four-spheres");
    EXPECT_EQ(back.size, (ImageSize{320, 200}));
    EXPECT_EQ(back.lights.ambient(), glm::vec3(0.2f));
    EXPECT_EQ(back.camera.desc().eye, camera.eye);
    EXPECT_EQ(back.camera.desc().target, camera.target);
    EXPECT_EQ(back.camera.desc().up, camera.up);
    EXPECT_EQ(back.camera.desc().fovYDegrees, 47.5f);
    ASSERT_EQ(back.objects.size(), scene.objects.size());
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const lighting::Material &a = scene.materialOf(i), &b = back.materialOf(i);
        EXPECT_EQ(a.model, b.model) << i;
        EXPECT_EQ(a.shading, b.shading) << i;
        EXPECT_EQ(a.rd, b.rd) << i;
        EXPECT_EQ(a.smoothness, b.smoothness) << i;
        EXPECT_EQ(a.h, b.h) << i;
        EXPECT_EQ(back.objects[i].transform.matrix(0.0), scene.objects[i].transform.matrix(0.0))
            << "transforms are kept as written";
        EXPECT_EQ(back.objects[i].mesh->indices.size(), scene.objects[i].mesh->indices.size());
    }
    ASSERT_EQ(back.lights.lights().size(), 1u);
    EXPECT_EQ(back.lights.lights()[0].position, scene.lights.lights()[0].position);
    // Numbers are written as the shortest decimal of their float, for a file people read.
    EXPECT_NE(json.find("0.385"), std::string::npos);
    EXPECT_EQ(json.find("0.38499"), std::string::npos);
    // Vectors stay on one line, as people write them.
    EXPECT_NE(json.find("\"up\": [0.0, 0.0, -1.0]"), std::string::npos) << json;
    EXPECT_NE(json.find("\"size\": [320, 200]"), std::string::npos) << json;
}

// The viewer moves and turns spots, and lights that ride on objects: a saved file holds a
// spot's new place and direction, and an attached light's in its object's own space.
// Ctrl+S of four-spheres once copied every parameter into each object and left the named
// material unused, so editing it afterwards changed nothing.
TEST(SceneWriter, NamedMaterialsStayNamedAndOnlyAnEditedObjectGetsItsOwn) {
    Scene scene = loadBuiltinScene("four-spheres");
    ASSERT_FALSE(scene.materials.namedIds().empty());
    const std::string name = scene.materials.name(scene.materials.namedIds().front());
    scene::ownSurface(scene, 2).params.rd = glm::vec3(0.9f, 0.1f, 0.2f);

    const auto json = nlohmann::json::parse(sceneToJson(scene));
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const auto& material = json["objects"][i]["material"];
        if (i == 2) {
            ASSERT_TRUE(material.is_object()) << "the edited object has its own material";
            EXPECT_EQ(material["rd"], nlohmann::json::parse("[0.9, 0.1, 0.2]"));
        } else {
            EXPECT_EQ(material, name) << "object " << i << " keeps the named material";
        }
    }
    EXPECT_TRUE(json["materials"][name].contains("h"));
    const Scene back = parseScene(json.dump(), "saved.json", ".");
    EXPECT_EQ(back.materialOf(0), scene.materialOf(0));
    EXPECT_EQ(back.materialOf(2), scene.materialOf(2));
}

// --preset changes a named material for every object that shares it; the saved entry has the
// change, so the objects that keep the name render as they did.
TEST(SceneWriter, ANamedMaterialChangedForEveryObjectIsSavedInItsEntry) {
    Scene scene = loadBuiltinScene("four-spheres");
    scene.overrideModel(*lighting::findModel("blinn"));
    scene.applyPresets(scene.lights.ambient());
    const auto json = nlohmann::json::parse(sceneToJson(scene));
    const Scene back = parseScene(json.dump(), "saved.json", ".");
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        EXPECT_EQ(back.materialOf(i), scene.materialOf(i)) << "object " << i;
    }
}

TEST(SceneWriter, MovedSpotAndAttachedLightsReadBackWhereTheyWere) {
    const auto file = std::filesystem::temp_directory_path() / "shadelab-writer-lights.json";
    std::ofstream(file) << R"({"camera": {"eye": [0, 0, 5], "target": [0, 0, 0]},
        "lights": [{"type": "spot", "position": [0, 4, 0], "direction": [0, -1, 0]},
                   {"type": "point", "attachedTo": "cart", "position": [0, 1, 0]}],
        "objects": [{"name": "cart", "mesh": "cube", "material": {},
                     "transform": [{"translate": [2, 0, 0]}]}]})";
    Scene scene = loadSceneFile(file);
    Light spot = scene.lights.lights()[0];
    spot.position = {1.0f, 3.0f, -1.0f};
    spot.direction = {0.5f, -1.0f, 0.0f};
    scene.lights.set(0, spot);
    Light carried = scene.lights.lights()[1];
    ASSERT_EQ(carried.position, glm::vec3(2, 1, 0));
    carried.position = {2.5f, 1.5f, 0.0f}; // moved in the world, as the viewer does
    carried.localPosition = {0.5f, 1.5f, 0.0f};
    scene.lights.set(1, carried);

    const Scene back = parseScene(sceneToJson(scene, ImageSize{64, 64}), "saved.json", ".");
    std::filesystem::remove(file);
    ASSERT_EQ(back.lights.lights().size(), 2u);
    EXPECT_EQ(back.lights.lights()[0].position, spot.position);
    EXPECT_EQ(back.lights.lights()[0].direction, spot.direction);
    EXPECT_EQ(back.lights.lights()[1].attachedTo, 0);
    EXPECT_EQ(back.lights.lights()[1].localPosition, carried.localPosition);
    EXPECT_EQ(back.lights.lights()[1].position, carried.position);
}

TEST(SceneWriter, KeysItDoesNotKnowStayWithTheirObjects) {
    const auto file = std::filesystem::temp_directory_path() / "shadelab-writer-test.json";
    const auto write = [&](const std::string& materialExtra) {
        std::ofstream(file) << R"({"format": 1, "camera": {"eye": [0, 0, 5], "target": [0, 0, 0]},
            "materials": {"shiny": {"model": "blinn", "h": 90}},
            "objects": [{"mesh": "sphere", "material": "shiny"},
                        {"mesh": "cube", "material": {"model": "lambert")"
                            << materialExtra << R"(},
                         "transform": [{"translate": [2, 0, 0]}]}]})";
    };
    write("");
    Scene scene = loadSceneFile(file);
    scene::ownSurface(scene, 0).params.h = 12.0f;
    // The source gains a key this build does not know (as a later one's "texture" would be):
    // the writer reads the source again and must carry the key along.
    write(R"(, "texture": "wood.png")");
    const nlohmann::json saved = nlohmann::json::parse(sceneToJson(scene));
    std::filesystem::remove(file);
    EXPECT_EQ(saved["objects"][0]["material"]["h"], 12.0) << "the named material, inlined";
    EXPECT_EQ(saved["objects"][0]["material"]["model"], "blinn");
    EXPECT_EQ(saved["objects"][1]["material"]["texture"], "wood.png");
    EXPECT_EQ(saved["objects"][1]["material"]["model"], "lambert");
    EXPECT_EQ(saved["objects"][1]["transform"][0]["translate"][0], 2);
    EXPECT_EQ(saved["materials"]["shiny"]["h"], 90) << "the file's own table is kept";
}

// A built-in scene's images are compiled into the binary: saved, each is a "builtin:" name of
// one of them, never a path into the source tree; its OBJ models are absolute paths that exist
// (the mesh reader reads no "builtin:" names). The file loads anywhere.
TEST(SceneWriter, EveryFileASavedBuiltInSceneNamesExists) {
    const std::filesystem::path scenes = SHADELAB_SCENES_DIR;
    for (const char* name : {"textures", "forest", "vase"}) {
        const Scene scene = loadBuiltinScene(name);
        const std::string json = sceneToJson(scene, std::nullopt, scenes);
        std::size_t files = 0;
        const std::function<void(const nlohmann::json&, const std::string&)> check =
            [&](const nlohmann::json& node, const std::string& key) {
                static const std::set<std::string> faces{"px", "nx", "py", "ny", "pz", "nz"};
                if (node.is_string() && (key == "file" || faces.count(key) != 0)) {
                    const std::string text = node.get<std::string>();
                    const std::filesystem::path path = text;
                    if (text.rfind("builtin:", 0) == 0) {
                        EXPECT_NE(loader::embeddedAsset(text.substr(8)), nullptr) << text;
                    } else {
                        EXPECT_NE(text.find(".obj"), std::string::npos)
                            << name << ": only meshes stay paths, got " << text;
                        EXPECT_TRUE(path.is_absolute()) << name << ": " << path;
                        EXPECT_TRUE(std::filesystem::exists(path)) << name << ": " << path;
                    }
                    ++files;
                }
                if (node.is_structured()) {
                    for (const auto& [k, v] : node.items()) {
                        check(v, node.is_object() ? k : key);
                    }
                }
            };
        check(nlohmann::json::parse(json)["materials"], "");
        check(nlohmann::json::parse(json)["objects"], "");
        check(nlohmann::json::parse(json)["sky"], "");
        EXPECT_GT(files, 0u) << name;
        const auto elsewhere = std::filesystem::temp_directory_path() / "shadelab-saved-builtin";
        EXPECT_NO_THROW((void)parseScene(json, "saved.json", elsewhere)) << name;
    }
}

TEST(SceneWriter, ASavedSceneSavesAgainToTheSameText) {
    const Scene scene = loadBuiltinScene("eight-lights");
    const std::string once = sceneToJson(scene);
    const Scene back = parseScene(once, "once.json", ".");
    EXPECT_EQ(back.lights.lights().size(), scene.lights.lights().size());
    EXPECT_EQ(sceneToJson(back), once) << "nothing drifts from one save to the next";
}

} // namespace
} // namespace shadelab::scene
