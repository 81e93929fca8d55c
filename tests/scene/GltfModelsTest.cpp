// SPDX-License-Identifier: MIT
// glTF 2.0 models in the scene loader (issue 21, point 3): the node tree becomes pickable parts
// named OBJECT/NODE with their matrices, metallic-roughness maps onto Cook-Torrance GGX by the
// rules of docs/lighting.md, every file the model names stays inside its folder, and each
// hostile file of scripts/make-gltf-models.py is refused with one line naming the file and
// the fix (tests/data/gltf-models).

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>

#include "lighting/Registry.h"
#include "scene/SceneLoader.h"
#include "scene/SceneWriter.h"

namespace shadelab::scene {
namespace {

const std::filesystem::path models = SHADELAB_GLTF_MODELS_DIR;

Scene load(const std::string& file, const std::string& rest = "",
           const std::filesystem::path& folder = models) {
    return parseScene(R"({"camera": {"eye": [0, 0, 3], "target": [0, 0, 0]},
                          "objects": [{"name": "model", "mesh": {"file": ")" +
                          file + "\"" + rest + "}}]}",
                      "m.json", folder);
}

std::string errorOf(const std::string& file, const std::string& rest = "") {
    try {
        load(file, rest);
    } catch (const SceneError& error) {
        return error.what();
    }
    return "loaded";
}

// Saves `scene` (read from a file, as the writer needs) and reads it back.
Scene savedAndRead(const std::string& mesh) {
    const std::filesystem::path file = std::filesystem::temp_directory_path() /
                                       ("shadelab-gltf-" + std::to_string(::getpid()) + ".json");
    {
        std::ofstream out(file);
        out << R"({"camera": {"eye": [0, 0, 3], "target": [0, 0, 0]},
                   "objects": [{"name": "model", "mesh": )"
            << mesh << "}]}";
    }
    const Scene scene = loadSceneFile(file);
    const std::string saved = sceneToJson(scene);
    std::filesystem::remove(file);
    return parseScene(saved, "again.json", models);
}

// Sets an environment variable for one test's scope.
struct ScopedEnv {
    const char* name;
    ScopedEnv(const char* n, const char* value) : name(n) { ::setenv(n, value, 1); }
    ~ScopedEnv() { ::unsetenv(name); }
};

void expectNear(const glm::vec3& a, const glm::vec3& b) {
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(a[c], b[c], 1e-5f) << "component " << c;
    }
}

TEST(GltfModels, TheCubeIsOnePartWithItsTexturedCookTorranceMaterial) {
    for (const char* file : {"cube.gltf", "cube.glb"}) {
        SCOPED_TRACE(file);
        const Scene scene = load(file);
        ASSERT_EQ(scene.objects.size(), 2u);
        EXPECT_EQ(scene.objects[0].mesh, nullptr) << "the object is the group of the root nodes";
        const Object& cube = scene.objects[1];
        EXPECT_EQ(cube.name, "model/cube");
        EXPECT_EQ(cube.parent, 0);
        EXPECT_TRUE(cube.filePart);
        ASSERT_NE(cube.mesh, nullptr);
        EXPECT_EQ(cube.mesh->triangleCount(), 12u);
        EXPECT_EQ(cube.mesh->vertices.size(), 24u);
        EXPECT_EQ(scene.materialOf(cube).model, *lighting::findModel("cook-torrance"));
        EXPECT_EQ(scene.materialOf(cube).distribution, lighting::Distribution::Ggx);
        EXPECT_FLOAT_EQ(scene.materialOf(cube).roughness, 0.25f) << "m = r^2 with r = 0.5";
        expectNear(scene.materialOf(cube).rd, glm::vec3(1.0f));
        expectNear(scene.materialOf(cube).f0, glm::vec3(0.04f));
        ASSERT_TRUE(scene.surfaceOf(cube).texture);
        EXPECT_EQ(scene.surfaceOf(cube).texture.texture->image.width(), 16);
        // glTF's uv (0, 0) is the top-left corner; shadelab's is the bottom-left.
        EXPECT_FLOAT_EQ(cube.mesh->vertices[0].uv.y, 0.0f);
        EXPECT_FLOAT_EQ(cube.mesh->vertices[2].uv.y, 1.0f);
    }
}

TEST(GltfModels, TheNodeTreeBecomesChildrenWithTheirMatrices) {
    const Scene scene = load("hierarchy.gltf");
    ASSERT_EQ(scene.objects.size(), 3u);
    const Object& base = scene.objects[1];
    const Object& top = scene.objects[2];
    EXPECT_EQ(base.name, "model/base");
    EXPECT_EQ(top.name, "model/top");
    EXPECT_EQ(base.parent, 0);
    EXPECT_EQ(top.parent, 1);
    expectNear(scene.materialOf(base).rd, glm::vec3(0.8f, 0.15f, 0.1f));
    expectNear(scene.materialOf(top).rd, glm::vec3(0.1f, 0.3f, 0.8f));
    // base: scale 0.5, then (-0.6, -0.3, 0); top: T * R * S in base's space.
    const glm::mat4 baseMatrix =
        glm::scale(glm::translate(glm::mat4(1.0f), {-0.6f, -0.3f, 0.0f}), glm::vec3(0.5f));
    const glm::mat4 topMatrix =
        glm::scale(glm::translate(glm::mat4(1.0f), {2.4f, 1.2f, 0.0f}) *
                       glm::mat4_cast(glm::angleAxis(glm::radians(45.0f), glm::vec3(0, 0, 1))),
                   glm::vec3(0.6f));
    const std::vector<glm::mat4> world = scene.worldMatrices(0.0);
    const glm::vec4 corner(1.0f, 1.0f, 1.0f, 1.0f);
    expectNear(glm::vec3(world[1] * corner), glm::vec3(baseMatrix * corner));
    expectNear(glm::vec3(world[2] * corner), glm::vec3(baseMatrix * topMatrix * corner));
}

TEST(GltfModels, MetallicRoughnessMapsOntoCookTorranceGgx) {
    const Scene metalScene = load("metal-sphere.gltf");
    const Object& metal = metalScene.objects[1];
    // a metal has no diffuse term
    expectNear(metalScene.materialOf(metal).rd, glm::vec3(0.0f));
    // f0 = its base colour
    expectNear(metalScene.materialOf(metal).f0, glm::vec3(1.0f, 0.78f, 0.34f));
    EXPECT_NEAR(metalScene.materialOf(metal).roughness, 0.35f * 0.35f, 1e-6f);
    const Scene roughScene = load("rough-sphere.gltf");
    const Object& rough = roughScene.objects[1];
    expectNear(roughScene.materialOf(rough).rd, glm::vec3(0.8f, 0.2f, 0.15f));
    expectNear(roughScene.materialOf(rough).f0, glm::vec3(0.04f));
    EXPECT_NEAR(roughScene.materialOf(rough).roughness, 0.81f, 1e-6f);
    EXPECT_EQ(rough.mesh->triangleCount(), 2u * 32u * 15u);
}

// The base colour's alpha is the opacity, and the three alpha modes are shadelab's three
// (docs/lighting.md, "Transparency"); an opaque material ignores its alpha.
TEST(GltfModels, AlphaModesAndTheBaseColoursAlphaBecomeTheTransparencyKeys) {
    const lighting::Material glass = load("glass-sphere.gltf").materialOf(1);
    EXPECT_EQ(glass.alphaMode, lighting::AlphaMode::Blend);
    EXPECT_NEAR(glass.opacity, 0.4f, 1e-6f);
    const lighting::Material mask = load("mask-sphere.gltf").materialOf(1);
    EXPECT_EQ(mask.alphaMode, lighting::AlphaMode::Mask);
    EXPECT_NEAR(mask.opacity, 0.4f, 1e-6f);
    EXPECT_NEAR(mask.alphaCutoff, 0.3f, 1e-6f);
    const lighting::Material opaque = load("opaque-alpha-sphere.gltf").materialOf(1);
    EXPECT_EQ(opaque.alphaMode, lighting::AlphaMode::Opaque);
    EXPECT_EQ(opaque.opacity, 1.0f);
}

TEST(GltfModels, MaterialsSceneDrawsEveryPrimitiveWithTheScenesMaterial) {
    const Scene scene =
        load("hierarchy.gltf", R"(, "materials": "scene"}, "material": {"rd": 0.5)");
    for (std::size_t i = 1; i < scene.objects.size(); ++i) {
        EXPECT_EQ(scene.materialOf(i).rd, glm::vec3(0.5f));
        EXPECT_EQ(scene.materialOf(i).model, lighting::defaultModel());
    }
}

TEST(GltfModels, TheWriterLeavesTheModelsPartsToTheFile) {
    const Scene again =
        savedAndRead(R"({"file": ")" + (models / "hierarchy.gltf").string() + R"("})");
    EXPECT_EQ(again.objects.size(), 3u);
}

TEST(GltfModels, UseFileLightsBringsTheLightsOnTheirNodesAndTheFirstCamera) {
    EXPECT_EQ(load("lights.gltf").lights.lights().size(), 0u) << "off by default";
    const Scene scene = load("lights.gltf", R"(, "useFileLights": true)");
    ASSERT_EQ(scene.objects.size(), 5u);
    EXPECT_EQ(scene.objects[2].name, "model/lamp");
    const auto& lights = scene.lights.lights();
    ASSERT_EQ(lights.size(), 2u);
    EXPECT_EQ(scene.modelLights, 2u);
    EXPECT_EQ(lights[0].type, LightType::Point);
    EXPECT_EQ(lights[0].attachedTo, 2);
    expectNear(lights[0].position, glm::vec3(0.0f, 2.0f, 2.0f));
    // Li = colour * intensity / pi, with inverse-square attenuation.
    expectNear(lights[0].color, glm::vec3(2.0f, 1.8f, 1.6f));
    expectNear(lights[0].attenuation, glm::vec3(0.0f, 0.0f, 1.0f));
    EXPECT_EQ(lights[1].type, LightType::Directional);
    // the sun's -z turned down
    expectNear(lights[1].direction, glm::vec3(0.0f, -1.0f, 0.0f));
    expectNear(lights[1].color, glm::vec3(0.5f));
    expectNear(scene.camera.desc().eye, glm::vec3(0.0f, 0.0f, 5.0f));
    expectNear(scene.camera.desc().target, glm::vec3(0.0f, 0.0f, 4.0f));
    EXPECT_NEAR(scene.camera.desc().fovYDegrees, 34.3775f, 1e-3f);
    // The file's lights are the loader's: a saved scene does not list them.
    const Scene again = savedAndRead(R"({"file": ")" + (models / "lights.gltf").string() +
                                     R"(", "useFileLights": true})");
    EXPECT_EQ(again.lights.lights().size(), 2u);
    EXPECT_NE(errorOf("../obj-models/groups.obj", R"(, "useFileLights": true)")
                  .find("applies to glTF files only"),
              std::string::npos);
}

TEST(GltfModels, HostileFilesAreRefusedWithOneLineNamingTheFileAndTheFix) {
    const ScopedEnv small("SHADELAB_MAX_OBJ_BYTES", "65536");
    const std::pair<const char*, const char*> cases[] = {
        {"escape.gltf", "lies outside the model's folder; keep the model's files in its folder"},
        {"absolute.gltf", "is an absolute path; write it relative to the model's folder"},
        {"devzero.gltf", "\"/dev/zero\" that it names is an absolute path"},
        {"big-data-uri.gltf", "a data: URI of 20037 bytes is larger than the limit of 16384"},
        {"bad-accessor.gltf", "accessors[0]: reads 100 elements past the end of its bufferView"},
        {"bad-index.gltf", "index 2 is 7, past the 3 vertices; fix the index buffer"},
        {"two-parents.gltf", "nodes[2] has two parents"},
        {"deep.gltf", "nodes[256] lies more than 256 levels deep in the node tree; flatten"},
        {"image-outside.glb", "images[0]: its bufferView lies outside its buffer"},
    };
    for (const auto& [file, expected] : cases) {
        const std::string error = errorOf(file);
        EXPECT_NE(error.find(expected), std::string::npos) << file << ": " << error;
        EXPECT_NE(error.find(std::string("mesh file ") + SHADELAB_GLTF_MODELS_DIR + "/" + file),
                  std::string::npos)
            << error;
        EXPECT_EQ(error.find('\n'), std::string::npos) << "one line: " << error;
    }
}

TEST(GltfModels, TheTriangleBudgetIsChargedBeforeTheMeshesAreBuilt) {
    const ScopedEnv small("SHADELAB_MAX_TRIANGLES", "100");
    const std::string error = errorOf("rough-sphere.gltf");
    EXPECT_NE(error.find("SHADELAB_MAX_TRIANGLES"), std::string::npos) << error;
}

TEST(GltfModels, ABufferBehindASymbolicLinkIsRefused) {
    const std::filesystem::path folder =
        std::filesystem::temp_directory_path() / ("shadelab-gltf-" + std::to_string(::getpid()));
    std::filesystem::create_directories(folder);
    std::filesystem::copy_file(models / "cube.gltf", folder / "cube.gltf",
                               std::filesystem::copy_options::overwrite_existing);
    std::filesystem::copy_file(models / "checker.png", folder / "checker.png",
                               std::filesystem::copy_options::overwrite_existing);
    std::filesystem::remove(folder / "cube.bin");
    std::filesystem::create_symlink(models / "cube.bin", folder / "cube.bin");
    std::string error = "loaded";
    try {
        load("cube.gltf", "", folder);
    } catch (const SceneError& e) {
        error = e.what();
    }
    std::filesystem::remove_all(folder);
    EXPECT_NE(error.find("\"cube.bin\" that it names is or passes through a symbolic link"),
              std::string::npos)
        << error;
}

TEST(GltfModels, AMissingImageIsAWarningAndTheCubeIsDrawnUntextured) {
    const std::filesystem::path folder = std::filesystem::temp_directory_path() /
                                         ("shadelab-gltf-img-" + std::to_string(::getpid()));
    std::filesystem::create_directories(folder);
    for (const char* file : {"cube.gltf", "cube.bin"}) {
        std::filesystem::copy_file(models / file, folder / file,
                                   std::filesystem::copy_options::overwrite_existing);
    }
    const Scene scene = load("cube.gltf", "", folder);
    std::filesystem::remove_all(folder);
    EXPECT_FALSE(scene.surfaceOf(1).texture);
    bool warned = false;
    for (const std::string& line : scene.meshWarnings) {
        warned = warned ||
                 line.find("\"checker.png\" is not in the model's folder") != std::string::npos;
    }
    EXPECT_TRUE(warned);
}

} // namespace
} // namespace shadelab::scene
