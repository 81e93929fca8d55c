// SPDX-License-Identifier: MIT
// The loader's happy path: the shipped scenes, defaults, mesh sharing and transforms.

#include <filesystem>
#include <fstream>
#include <string>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "lighting/Registry.h"
#include "scene/SceneEdits.h"
#include "scene/SceneLoader.h"

namespace shadelab::scene {
namespace {

const std::filesystem::path scenesDir = SHADELAB_SCENES_DIR;

void expectNear(const glm::mat4& a, const glm::mat4& b) {
    for (int c = 0; c < 4; ++c) {
        for (int r = 0; r < 4; ++r) {
            EXPECT_NEAR(a[c][r], b[c][r], 1e-5f) << "at column " << c << ", row " << r;
        }
    }
}

std::string minimal(const std::string& objects) {
    return R"({"camera": {"eye": [0, 0, 5], "target": [0, 0, 0]}, "objects": )" + objects + "}";
}

TEST(SceneLoader, FourSpheresFile) {
    const Scene scene = loadSceneFile(scenesDir / "four-spheres.json");
    EXPECT_EQ(scene.name, "four-spheres");
    EXPECT_EQ(scene.size, (ImageSize{1280, 720}));
    EXPECT_EQ(scene.background, glm::vec3(0.0f));
    EXPECT_EQ(scene.colorSpace, ColorSpace::Linear);
    ASSERT_TRUE(scene.sourceFile.has_value());

    const CameraDesc& camera = scene.camera.desc();
    EXPECT_EQ(camera.eye, glm::vec3(0, 8, 0));
    EXPECT_EQ(camera.target, glm::vec3(0, 0, 0));
    EXPECT_EQ(camera.up, glm::vec3(0, 0, -1));
    EXPECT_FLOAT_EQ(camera.fovYDegrees, 60.0f);
    EXPECT_FLOAT_EQ(camera.near, 0.1f);
    EXPECT_FLOAT_EQ(camera.far, 100.0f);

    ASSERT_EQ(scene.lights.lights().size(), 1u);
    const Light& light = scene.lights.lights()[0];
    EXPECT_EQ(light.type, LightType::Point);
    EXPECT_EQ(light.position, glm::vec3(0.0f));
    EXPECT_EQ(light.color, glm::vec3(1.0f));
    EXPECT_EQ(light.attenuation, glm::vec3(1, 0, 0));
    EXPECT_EQ(scene.lights.ambient(), glm::vec3(1.0f));

    const std::optional<MaterialId> named = scene.materials.find("lecture-blue");
    ASSERT_TRUE(named.has_value());
    ASSERT_EQ(scene.objects.size(), 4u);
    const char* names[] = {"east", "west", "south", "north"};
    const glm::vec3 offsets[] = {{2, 0, 0}, {-2, 0, 0}, {0, 0, 2}, {0, 0, -2}};
    for (std::size_t i = 0; i < 4; ++i) {
        const Object& object = scene.objects[i];
        EXPECT_EQ(object.name, names[i]);
        EXPECT_EQ(object.mesh, scene.objects[0].mesh) << "one mesh shared by all four spheres";
        EXPECT_EQ(object.meshLabel, "sphere 48x31");
        EXPECT_EQ(object.material, *named) << "each sphere holds the named material itself";
        EXPECT_FLOAT_EQ(scene.materialOf(object).h, 40.0f);
        EXPECT_EQ(scene.materialOf(object).model, *lighting::findModel("phong"));
        EXPECT_EQ(scene.materialOf(object).shading, lighting::Shading::Phong);
        EXPECT_EQ(scene.materialOf(object).ra, glm::vec3(0.1f));
        EXPECT_EQ(scene.materialOf(object).rd, glm::vec3(0.385f, 0.647f, 0.812f));
        EXPECT_EQ(scene.materialOf(object).rs, glm::vec3(1.0f));
        expectNear(object.transform.matrix(0.0), glm::translate(glm::mat4(1.0f), offsets[i]));
    }
    ASSERT_NE(scene.objects[0].mesh, nullptr);
    EXPECT_EQ(scene.objects[0].mesh->triangleCount(), 2880u);
    EXPECT_EQ(scene.objects[0].mesh.use_count(), 4);
}

TEST(SceneLoader, TriangleBuiltin) {
    const Scene scene = loadScene("triangle");
    EXPECT_EQ(scene.name, "triangle");
    EXPECT_FALSE(scene.sourceFile.has_value());
    EXPECT_EQ(scene.size, (ImageSize{640, 480}));
    EXPECT_EQ(scene.background, glm::vec3(0.1f));
    EXPECT_FLOAT_EQ(scene.camera.desc().fovYDegrees, 45.0f);
    EXPECT_EQ(scene.camera.desc().up, glm::vec3(0, 1, 0));
    ASSERT_EQ(scene.lights.lights().size(), 1u);
    EXPECT_EQ(scene.lights.lights()[0].position, glm::vec3(0, 0, 2));
    EXPECT_EQ(scene.lights.lights()[0].color, glm::vec3(1.0f));
    ASSERT_EQ(scene.objects.size(), 1u);
    EXPECT_EQ(scene.objects[0].meshLabel, "triangle");
    EXPECT_EQ(scene.materialOf(0).model, *lighting::findModel("constant"));
    EXPECT_EQ(scene.materialOf(0).rd, glm::vec3(1, 0.5f, 0));
    EXPECT_EQ(scene.objects[0].mesh->triangleCount(), 1u);
}

TEST(SceneLoader, EveryBuiltinSceneLoads) {
    ASSERT_FALSE(builtinScenes().empty());
    for (const BuiltinScene& builtin : builtinScenes()) {
        EXPECT_NO_THROW(loadBuiltinScene(builtin.name)) << builtin.name;
        EXPECT_EQ(loadScene(std::string(builtin.name)).name, builtin.name);
    }
}

TEST(SceneLoader, FileAndBuiltinAgree) {
    const Scene fromFile = loadScene((scenesDir / "four-spheres.json").string());
    const Scene builtin = loadScene("four-spheres");
    EXPECT_EQ(fromFile.objects.size(), builtin.objects.size());
    EXPECT_EQ(fromFile.camera.desc().eye, builtin.camera.desc().eye);
}

TEST(SceneLoader, DefaultsWhenKeysAreLeftOut) {
    const Scene scene =
        parseScene(minimal(R"([{"mesh": "cube", "material": {}}])"), "dir/my-scene.json", ".");
    EXPECT_EQ(scene.name, "my-scene");
    EXPECT_EQ(scene.size, (ImageSize{1280, 720}));
    EXPECT_EQ(scene.colorSpace, ColorSpace::Linear);
    EXPECT_EQ(scene.lights.ambient(), glm::vec3(1.0f));
    EXPECT_TRUE(scene.lights.lights().empty());
    EXPECT_FLOAT_EQ(scene.camera.desc().fovYDegrees, 60.0f);
    EXPECT_FLOAT_EQ(scene.camera.desc().near, 0.1f);
    EXPECT_FLOAT_EQ(scene.camera.desc().far, 100.0f);
    const lighting::Material& m = scene.materialOf(0);
    const lighting::Material defaults;
    EXPECT_EQ(m.model, lighting::defaultModel());
    EXPECT_EQ(m.shading, lighting::Shading::Phong);
    EXPECT_EQ(m.rd, defaults.rd);
    EXPECT_FLOAT_EQ(m.h, 32.0f);
    EXPECT_FLOAT_EQ(m.roughness, 0.3f);
    EXPECT_EQ(scene.objects[0].transform.size(), 0u);
    expectNear(scene.objects[0].transform.matrix(0.0), glm::mat4(1.0f));
}

TEST(SceneLoader, EveryParameterOfEveryModelIsAccepted) {
    for (const lighting::ModelInfo& info : lighting::models()) {
        std::string material = R"({"model": ")" + std::string(info.name) + "\"";
        for (std::string_view parameter : info.parameters) {
            material += ", \"" + std::string(parameter) + "\": ";
            material += parameter == "distribution" ? "\"ggx\"" : "0.5";
        }
        material += "}";
        const Scene scene = parseScene(
            minimal(R"([{"mesh": "sphere", "material": )" + material + "}]"), "m.json", ".");
        EXPECT_EQ(scene.materialOf(0).model, *lighting::findModel(info.name));
    }
}

TEST(SceneLoader, AllMaterialParameters) {
    const Scene scene = parseScene(minimal(R"([{"mesh": "plane", "material": {
        "model": "ward", "shading": "gouraud", "ra": [0.1, 0.2, 0.3], "rd": 0.5, "rs": 0.25,
        "h": 7, "roughness": 1, "f0": [0.9, 0.8, 0.7], "distribution": "ggx",
        "smoothness": 0.1, "metalness": 0.2, "transparency": 0.3,
        "alphaX": 0.05, "alphaY": 0.6, "nu": 0, "nv": 1000}}])"),
                                   "m.json", ".");
    const lighting::Material& m = scene.materialOf(0);
    EXPECT_EQ(m.model, *lighting::findModel("ward"));
    EXPECT_EQ(m.shading, lighting::Shading::Gouraud);
    EXPECT_EQ(m.ra, glm::vec3(0.1f, 0.2f, 0.3f));
    EXPECT_EQ(m.rd, glm::vec3(0.5f));
    EXPECT_EQ(m.rs, glm::vec3(0.25f));
    EXPECT_FLOAT_EQ(m.h, 7.0f);
    EXPECT_FLOAT_EQ(m.roughness, 1.0f);
    EXPECT_EQ(m.f0, glm::vec3(0.9f, 0.8f, 0.7f));
    EXPECT_EQ(m.distribution, lighting::Distribution::Ggx);
    EXPECT_FLOAT_EQ(m.smoothness, 0.1f);
    EXPECT_FLOAT_EQ(m.metalness, 0.2f);
    EXPECT_FLOAT_EQ(m.transparency, 0.3f);
    EXPECT_FLOAT_EQ(m.alphaX, 0.05f);
    EXPECT_FLOAT_EQ(m.alphaY, 0.6f);
    EXPECT_FLOAT_EQ(m.nu, 0.0f);
    EXPECT_FLOAT_EQ(m.nv, 1000.0f);
}

TEST(SceneLoader, TopLevelValues) {
    const Scene scene = parseScene(R"({"format": 1, "name": "n", "size": [64, 32],
        "background": 0.25, "colorSpace": "srgb", "ambient": [0.5, 2, 0],
        "camera": {"eye": [1, 2, 3], "target": [0, 0, 0], "up": [0, 0, 1], "fovY": 30,
                   "near": 0.5, "far": 50},
        "lights": [{"type": "directional", "direction": [0, -2, 0], "color": 0.5},
                   {"type": "point", "position": [1, 1, 1], "color": [1, 0, 0],
                    "attenuation": [0, 0, 1]}],
        "objects": [{"mesh": "triangle", "material": {"model": "lambert"}}]})",
                                   "x.json", ".");
    EXPECT_EQ(scene.name, "n");
    EXPECT_EQ(scene.size, (ImageSize{64, 32}));
    EXPECT_EQ(scene.background, glm::vec3(0.25f));
    EXPECT_EQ(scene.colorSpace, ColorSpace::Srgb);
    EXPECT_EQ(scene.lights.ambient(), glm::vec3(0.5f, 2.0f, 0.0f));
    EXPECT_EQ(scene.camera.desc().up, glm::vec3(0, 0, 1));
    EXPECT_FLOAT_EQ(scene.camera.desc().near, 0.5f);
    EXPECT_FLOAT_EQ(scene.camera.desc().far, 50.0f);
    ASSERT_EQ(scene.lights.lights().size(), 2u);
    EXPECT_EQ(scene.lights.lights()[0].type, LightType::Directional);
    EXPECT_EQ(scene.lights.lights()[0].direction, glm::vec3(0, -2, 0));
    EXPECT_EQ(scene.lights.lights()[0].color, glm::vec3(0.5f));
    EXPECT_EQ(scene.lights.lights()[1].attenuation, glm::vec3(0, 0, 1));
    EXPECT_EQ(scene.lights.lights()[1].color, glm::vec3(1, 0, 0));
}

TEST(SceneLoader, MeshesAreSharedPerDescription) {
    const Scene scene = parseScene(minimal(R"([
        {"mesh": "sphere", "material": {}},
        {"mesh": {"type": "sphere"}, "material": {}},
        {"mesh": {"type": "sphere", "slices": 48, "stacks": 31}, "material": {}},
        {"mesh": {"type": "sphere", "slices": 8, "stacks": 4}, "material": {}},
        {"mesh": {"type": "sphere", "slices": 8, "stacks": 4}, "material": {}},
        {"mesh": "cube", "material": {}},
        {"mesh": {"type": "cube"}, "material": {}},
        {"mesh": "plane", "material": {}}])"),
                                   "m.json", ".");
    const auto& o = scene.objects;
    EXPECT_EQ(o[0].mesh, o[1].mesh);
    EXPECT_EQ(o[0].mesh, o[2].mesh);
    EXPECT_NE(o[0].mesh, o[3].mesh);
    EXPECT_EQ(o[3].mesh, o[4].mesh);
    EXPECT_EQ(o[3].meshLabel, "sphere 8x4");
    EXPECT_EQ(o[3].mesh->triangleCount(), 2u * 8u * 3u);
    EXPECT_EQ(o[5].mesh, o[6].mesh);
    EXPECT_EQ(o[5].meshLabel, "cube");
    EXPECT_EQ(o[5].mesh->triangleCount(), 12u);
    EXPECT_EQ(o[7].meshLabel, "plane");
    EXPECT_NE(o[7].mesh, o[5].mesh);
}

TEST(SceneLoader, ObjFileRelativeToBaseDirectory) {
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / "shadelab_scene_tests_obj";
    std::filesystem::create_directories(dir / "models");
    {
        std::ofstream obj(dir / "models" / "tri.obj");
        obj << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    }
    {
        std::ofstream file(dir / "s.json");
        file << minimal(R"([{"mesh": {"file": "models/tri.obj"}, "material": {}},
                            {"mesh": {"file": "models/../models/tri.obj"}, "material": {}}])");
    }
    const Scene scene = loadSceneFile(dir / "s.json");
    EXPECT_EQ(scene.name, "s");
    ASSERT_EQ(scene.objects.size(), 2u);
    EXPECT_EQ(scene.objects[0].mesh->triangleCount(), 1u);
    EXPECT_EQ(scene.objects[0].meshLabel, "models/tri.obj");
    EXPECT_EQ(scene.objects[0].mesh, scene.objects[1].mesh);
    std::filesystem::remove_all(dir);
}

TEST(SceneLoader, TransformOrderIsS1TimesS2TimesSn) {
    const Scene scene = parseScene(minimal(R"([{"mesh": "cube", "material": {},
        "transform": [{"translate": [1, 2, 3]},
                      {"rotate": {"axis": [0, 2, 0], "degrees": 30}},
                      {"scale": [2, 3, 4]},
                      {"rotate": {"axis": [1, 0, 0], "degrees": -45}},
                      {"scale": 0.5}]}])"),
                                   "t.json", ".");
    glm::mat4 expected(1.0f);
    expected = glm::translate(expected, glm::vec3(1, 2, 3));
    expected = glm::rotate(expected, glm::radians(30.0f), glm::vec3(0, 1, 0));
    expected = glm::scale(expected, glm::vec3(2, 3, 4));
    expected = glm::rotate(expected, glm::radians(-45.0f), glm::vec3(1, 0, 0));
    expected = glm::scale(expected, glm::vec3(0.5f));
    const Transform& t = scene.objects[0].transform;
    EXPECT_EQ(t.size(), 5u);
    EXPECT_FALSE(t.isDynamic());
    expectNear(t.matrix(0.0), expected);
    expectNear(t.matrix(10.0), expected);
    // The last step acts first: the vertex (1, 0, 0) is halved before anything else.
    const glm::vec4 p = t.matrix(0.0) * glm::vec4(0, 0, 0, 1);
    EXPECT_NEAR(p.x, 1.0f, 1e-6f);
    EXPECT_NEAR(p.y, 2.0f, 1e-6f);
    EXPECT_NEAR(p.z, 3.0f, 1e-6f);
}

TEST(SceneLoader, SpinAtAGivenTime) {
    const Scene scene = parseScene(minimal(R"([{"mesh": "sphere", "material": {},
        "transform": [{"translate": [-2, 0, 0]},
                      {"spin": {"axis": [0, 1, 0], "degreesPerSecond": 45}}]}])"),
                                   "t.json", ".");
    const Transform& t = scene.objects[0].transform;
    EXPECT_TRUE(t.isDynamic());
    const glm::mat4 base = glm::translate(glm::mat4(1.0f), glm::vec3(-2, 0, 0));
    expectNear(t.matrix(0.0), base);
    expectNear(t.matrix(2.0), glm::rotate(base, glm::radians(90.0f), glm::vec3(0, 1, 0)));
    // At t = 2 s the spin has turned +x by 90 degrees about +y, onto -z.
    const glm::vec4 p = t.matrix(2.0) * glm::vec4(1, 0, 0, 1);
    EXPECT_NEAR(p.x, -2.0f, 1e-5f);
    EXPECT_NEAR(p.z, -1.0f, 1e-5f);
    expectNear(t.matrix(8.0), base); // a full turn
}

} // namespace
} // namespace shadelab::scene

namespace shadelab::scene {
namespace {

// Every complete scene shown in docs/scene-format.md (a ```json block that starts with "{" and
// has "objects") must load, so the documentation cannot drift from the loader.
TEST(SceneLoader, DocumentationExamplesLoad) {
    std::ifstream in(std::filesystem::path(SHADELAB_DOCS_DIR) / "scene-format.md");
    ASSERT_TRUE(in) << "docs/scene-format.md is missing";
    std::string line;
    std::string block;
    bool inBlock = false;
    int scenes = 0;
    while (std::getline(in, line)) {
        if (!inBlock && line == "```json") {
            inBlock = true;
            block.clear();
        } else if (inBlock && line == "```") {
            inBlock = false;
            if (block.rfind("{", 0) == 0 && block.find("\"objects\"") != std::string::npos) {
                ++scenes;
                // Beside the glTF test models, where the model-alone example's cube.glb is.
                EXPECT_NO_THROW(parseScene(block, "doc example", SHADELAB_GLTF_MODELS_DIR))
                    << block;
            }
        } else if (inBlock) {
            block += line + "\n";
        }
    }
    EXPECT_GE(scenes, 2);
}

} // namespace
} // namespace shadelab::scene
