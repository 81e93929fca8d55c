// SPDX-License-Identifier: MIT
// Materials with identity (docs/architecture.md, "Materials"): the scene's table holds each
// material once, the loader gives objects that name one material its id, an edit of one
// object copies the material first, every edit gives a new version, and the writer writes
// "material": "name" exactly when the object holds the named entry.

#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "lighting/Registry.h"
#include "scene/SceneEdits.h"
#include "scene/SceneLoader.h"
#include "scene/SceneWriter.h"

namespace shadelab::scene {
namespace {

TEST(MaterialTable, ObjectsThatNameAMaterialHoldItsEntryAndInlineOnesWrittenAlikeShareOne) {
    const Scene spheres = loadBuiltinScene("four-spheres");
    const MaterialId blue = spheres.materials.find("lecture-blue").value();
    EXPECT_EQ(usersOf(spheres, blue), spheres.objects.size());
    const Scene scene = parseScene(R"({"camera": {"eye": [0, 0, 5], "target": [0, 0, 0]},
"materials": {"red": {"rd": [1, 0, 0]}},
"objects": [{"mesh": "sphere", "material": {"rd": [1, 0, 0]}},
            {"mesh": "sphere", "material": {"rd": [1, 0, 0]}},
            {"mesh": "sphere", "material": {"rd": [0, 1, 0]}},
            {"mesh": "sphere", "material": "red"}]})",
                                   "t.json", ".");
    EXPECT_EQ(scene.objects[0].material, scene.objects[1].material) << "written alike";
    EXPECT_NE(scene.objects[0].material, scene.objects[2].material);
    EXPECT_FALSE(scene.materials.isNamed(scene.objects[0].material));
    EXPECT_NE(scene.objects[3].material, scene.objects[0].material)
        << "a named material is its own entry, whatever its values";
    EXPECT_EQ(scene.materials.name(scene.objects[3].material), "red");
}

TEST(MaterialTable, AnObjectsEditCopiesTheSharedMaterialAndANamedEditReachesEveryUser) {
    Scene scene = loadBuiltinScene("four-spheres");
    const MaterialId blue = scene.materials.find("lecture-blue").value();
    const std::uint64_t loaded = scene.materials.version(blue);
    lighting::Material dull = scene.materialOf(1);
    dull.h = 3.0f;
    setObjectMaterial(scene, 1, dull);
    EXPECT_NE(scene.objects[1].material, blue);
    EXPECT_EQ(scene.materialOf(1).h, 3.0f);
    EXPECT_EQ(scene.materialOf(0).h, 40.0f) << "the others keep the named material";
    EXPECT_EQ(scene.materials.version(blue), loaded) << "the named entry was not touched";
    // Its own now: a second edit changes it in place, with a new version.
    const MaterialId own = scene.objects[1].material;
    const std::uint64_t first = scene.materials.version(own);
    dull.h = 5.0f;
    setObjectMaterial(scene, 1, dull);
    EXPECT_EQ(scene.objects[1].material, own);
    EXPECT_GT(scene.materials.version(own), first);
    // The same values again change nothing, not even the version.
    setObjectMaterial(scene, 1, dull);
    EXPECT_EQ(scene.materials.version(own) - first, 1u);

    lighting::Material red = scene.materials[blue].params;
    red.rd = glm::vec3(0.9f, 0.1f, 0.1f);
    setSharedMaterial(scene, blue, red);
    EXPECT_GT(scene.materials.version(blue), loaded);
    for (const std::size_t i : {0u, 2u, 3u}) {
        EXPECT_EQ(scene.materialOf(i).rd, red.rd) << i;
    }
    EXPECT_NE(scene.materialOf(1).rd, red.rd) << "object 1 has its own";
}

TEST(MaterialTable, AnEditOfOneOfTwoInlineObjectsWrittenAlikeLeavesTheOther) {
    Scene scene = parseScene(R"({"camera": {"eye": [0, 0, 5], "target": [0, 0, 0]},
"objects": [{"mesh": "sphere", "material": {"rd": 0.5}},
            {"mesh": "sphere", "material": {"rd": 0.5}}]})",
                             "t.json", ".");
    lighting::Material lighter = scene.materialOf(0);
    lighter.rd = glm::vec3(0.75f);
    setObjectMaterial(scene, 1, lighter);
    EXPECT_EQ(scene.materialOf(0).rd, glm::vec3(0.5f));
    EXPECT_EQ(scene.materialOf(1).rd, glm::vec3(0.75f));
}

TEST(MaterialTable, TheDefaultMaterialIsNeverEditedInPlace) {
    Scene scene;
    scene.objects.resize(2); // objects made in code hold the default material
    ASSERT_EQ(scene.objects[0].material, defaultMaterial);
    ownSurface(scene, 0).params.rd = glm::vec3(0.25f);
    EXPECT_NE(scene.objects[0].material, defaultMaterial);
    EXPECT_EQ(scene.materialOf(1), lighting::Material{}) << "the default stays the default";
}

// Versions are unique in the process, so a copy of a table (an undo snapshot, another scene)
// edited apart never shows one version for two different materials.
TEST(MaterialTable, VersionsOfTwoCopiesEditedApartNeverMeet) {
    MaterialTable a;
    const MaterialId id = a.add({}, "shared");
    MaterialTable b = a;
    a.edit(id).params.h = 2.0f;
    b.edit(id).params.h = 3.0f;
    EXPECT_NE(a.version(id), b.version(id));
    EXPECT_FALSE(a.sameContents(b));
}

bool namesInFile(const nlohmann::json& object, const std::string& name) {
    return object["material"].is_string() && object["material"] == name;
}

// The writer writes the name exactly when the object holds the named entry: an object given
// its own copy is written inline even with the named values, and one that names an edited
// material keeps the name, the entry carrying the edit.
TEST(MaterialTable, TheWriterNamesAMaterialExactlyWhenTheObjectHoldsTheNamedEntry) {
    Scene scene = loadBuiltinScene("four-spheres");
    const MaterialId blue = scene.materials.find("lecture-blue").value();
    ownMaterial(scene, 3); // a copy, values unchanged: the object's own all the same
    lighting::Material edited = scene.materials[blue].params;
    edited.h = 7.0f;
    setSharedMaterial(scene, blue, edited);
    const nlohmann::json json = nlohmann::json::parse(sceneToJson(scene));
    for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_TRUE(namesInFile(json["objects"][i], "lecture-blue")) << i;
    }
    ASSERT_TRUE(json["objects"][3]["material"].is_object()) << "its own copy is written inline";
    EXPECT_EQ(json["materials"]["lecture-blue"]["h"], 7.0);
    EXPECT_EQ(json["objects"][3]["material"]["h"], 40.0) << "the copy was made before the edit";
    const Scene back = parseScene(json.dump(), "saved.json", ".");
    const MaterialId named = back.materials.find("lecture-blue").value();
    for (std::size_t i = 0; i < 4; ++i) {
        EXPECT_EQ(back.objects[i].material == named, i < 3) << i;
        EXPECT_EQ(back.materialOf(i), scene.materialOf(i)) << i;
    }
}

// Every built-in scene written and read back: each object names the material it named, or
// has its own where it had its own, with the same parameters.
TEST(MaterialTable, EveryBuiltinSceneKeepsWhichObjectsNameWhichMaterialThroughTheWriter) {
    for (const BuiltinScene& builtin : builtinScenes()) {
        const Scene scene = loadBuiltinScene(builtin.name);
        const Scene back = parseScene(sceneToJson(scene), std::string(builtin.name) + ".json",
                                      SHADELAB_SCENES_DIR);
        ASSERT_EQ(back.objects.size(), scene.objects.size()) << builtin.name;
        for (std::size_t i = 0; i < scene.objects.size(); ++i) {
            const MaterialId was = scene.objects[i].material, is = back.objects[i].material;
            EXPECT_EQ(back.materials.name(is), scene.materials.name(was))
                << builtin.name << " object " << i;
            EXPECT_EQ(back.materialOf(i), scene.materialOf(i)) << builtin.name << " object " << i;
        }
    }
}

} // namespace
} // namespace shadelab::scene
