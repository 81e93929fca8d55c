// SPDX-License-Identifier: MIT
// glTF files as the specification allows them (issue 31, point 4): what glTF permits is read,
// what shadelab refuses is named by its real cause, and what is read but not drawn is said.
// Each file is a one-triangle model made here, changed in one way.

#include <sys/resource.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "scene/SceneLoader.h"

namespace shadelab::scene {
namespace {

using nlohmann::json;

// Three float positions (0,0,0), (1,0,0), (0,1,0): 36 bytes, in base64.
const char* const triangleData = "AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA";

json triangle() {
    return json::parse(std::string(R"({"asset": {"version": "2.0"}, "scene": 0,
      "scenes": [{"nodes": [0]}], "nodes": [{"name": "tri", "mesh": 0}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
      "buffers": [{"uri": "data:application/octet-stream;base64,)") +
                       triangleData + R"(", "byteLength": 36}],
      "bufferViews": [{"buffer": 0, "byteLength": 36}],
      "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                     "min": [0, 0, 0], "max": [1, 1, 0]}]})");
}

struct Folder {
    std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("shadelab-lenient-" + std::to_string(::getpid()));
    Folder() { std::filesystem::create_directories(dir); }
    ~Folder() { std::filesystem::remove_all(dir); }
};

// The triangle changed by `edit`, loaded as a scene's mesh (file lights on).
Scene loadEdited(const std::function<void(json&)>& edit) {
    const Folder folder;
    json model = triangle();
    edit(model);
    std::ofstream(folder.dir / "t.gltf") << model.dump();
    return parseScene(R"({"camera": {"eye": [0, 0, 3], "target": [0, 0, 0]},
        "objects": [{"name": "m", "mesh": {"file": "t.gltf", "useFileLights": true},
                     "material": {}}]})",
                      "m.json", folder.dir);
}

// What the loader says of the model, after "FILE:LINE:COL: objects[0].mesh.file: mesh file
// .../t.gltf: ".
std::string errorOf(const std::function<void(json&)>& edit) {
    try {
        loadEdited(edit);
    } catch (const SceneError& e) {
        const std::string text = e.what();
        const std::size_t at = text.find("t.gltf: ");
        return at == std::string::npos ? text : text.substr(at + 8);
    }
    return "loaded";
}

std::size_t triangles(const Scene& scene) {
    std::size_t n = 0;
    for (const Object& o : scene.objects) {
        n += o.mesh ? o.mesh->triangleCount() : 0;
    }
    return n;
}

bool warned(const Scene& scene, const std::string& text) {
    std::string all;
    for (const auto& w : scene.meshWarnings) {
        all += w + "\n";
    }
    for (const auto& w : scene.loadWarnings) {
        all += w + "\n";
    }
    return all.find(text) != std::string::npos;
}

const std::string prefix;

TEST(GltfLeniency, TheUnchangedTriangleLoads) {
    EXPECT_EQ(triangles(loadEdited([](json&) {})), 1u);
}

TEST(GltfLeniency, AnUnusedTextureWithoutASourceIsRead) {
    EXPECT_EQ(triangles(loadEdited([](json& m) { m["textures"] = json::parse(R"([{}])"); })), 1u);
}

TEST(GltfLeniency, AUsedTextureWithoutASourceIsDrawnWithoutItAndSaid) {
    const Scene scene = loadEdited([](json& m) {
        m["textures"] = json::parse(R"([{"sampler": 0}])");
        m["samplers"] = json::parse(R"([{}])");
        m["materials"] =
            json::parse(R"([{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}])");
        m["meshes"][0]["primitives"][0]["material"] = 0;
    });
    EXPECT_EQ(triangles(scene), 1u);
    EXPECT_TRUE(warned(scene, "texture 0 has no image source that shadelab reads"));
}

TEST(GltfLeniency, AnUnusedLightOfAnUnknownTypeIsRead) {
    const Scene scene = loadEdited([](json& m) {
        m["extensionsUsed"] = {"KHR_lights_punctual"};
        m["extensions"]["KHR_lights_punctual"]["lights"] = json::parse(R"([{"type": "area"}])");
    });
    EXPECT_EQ(triangles(scene), 1u);
    EXPECT_EQ(scene.modelLights, 0u);
}

TEST(GltfLeniency, AUsedLightOfAnUnknownTypeIsLeftOutWithAWarning) {
    const Scene scene = loadEdited([](json& m) {
        m["extensions"]["KHR_lights_punctual"]["lights"] =
            json::parse(R"([{"type": "area"}, {"type": "point"}])");
        m["nodes"].push_back(
            json::parse(R"({"extensions": {"KHR_lights_punctual": {"light": 0}}})"));
        m["nodes"].push_back(
            json::parse(R"({"extensions": {"KHR_lights_punctual": {"light": 1}}})"));
        m["scenes"][0]["nodes"] = {0, 1, 2};
    });
    EXPECT_EQ(scene.modelLights, 1u); // the point light only
    EXPECT_TRUE(warned(scene, "nodes[1] carries a light of the type 'area', which shadelab does "
                              "not know; it is left out"));
}

TEST(GltfLeniency, ABufferWithoutUriThatNothingReadsIsRead) {
    EXPECT_EQ(triangles(loadEdited(
                  [](json& m) { m["buffers"].push_back(json::parse(R"({"byteLength": 1024})")); })),
              1u);
}

TEST(GltfLeniency, AZeroScaleHidesTheNodeAndItsChildren) {
    const Scene scene = loadEdited([](json& m) {
        m["nodes"].push_back(
            json::parse(R"({"name": "hidden", "scale": [0, 0, 0], "children": [2]})"));
        m["nodes"].push_back(json::parse(R"({"name": "child", "mesh": 0})"));
        m["scenes"][0]["nodes"] = {0, 1};
    });
    EXPECT_EQ(triangles(scene), 1u); // the first node's, not the hidden two
    EXPECT_EQ(scene.objectIndex("m/hidden"), -1);
    EXPECT_EQ(scene.objectIndex("m/tri"), 1);
}

TEST(GltfLeniency, ARequiredExtensionIsNamedWithWhatItIs) {
    EXPECT_EQ(errorOf([](json& m) {
                  m["extensionsUsed"] = {"KHR_draco_mesh_compression"};
                  m["extensionsRequired"] = {"KHR_draco_mesh_compression"};
                  m["accessors"][0].erase("bufferView"); // as a Draco file's are
              }),
              prefix + "it requires the extension KHR_draco_mesh_compression (Draco-compressed "
                       "meshes), which shadelab does not read; export the model without it");
}

TEST(GltfLeniency, AMalformedDataUriIsNamedMalformed) {
    EXPECT_EQ(errorOf([](json& m) {
                  m["buffers"][0]["uri"] = "data:application/octet-stream;base64,AAAA!AAA";
              }),
              prefix +
                  "buffers[0].uri: the data: URI is malformed: character 42 of it is not base64; "
                  "write it as data:application/octet-stream;base64,<base64 bytes> (or "
                  "data:image/png;base64,... for an image)");
    EXPECT_NE(errorOf([](json& m) {
                  m["buffers"][0]["uri"] = "data:application/octet-stream,AAAA";
              }).find("the data: URI is malformed: it is not base64-encoded"),
              std::string::npos);
}

TEST(GltfLeniency, AnEmbeddedWebpImageIsNamedByItsType) {
    const auto withImage = [](const std::string& uri, bool used) {
        return [uri, used](json& m) {
            m["images"] = json::array({{{"uri", uri}}});
            if (used) {
                m["textures"] = json::parse(R"([{"source": 0}])");
            }
        };
    };
    EXPECT_EQ(errorOf(withImage("data:image/webp;base64,UklGRg==", true)),
              prefix + "images[0] is a WebP image, which shadelab does not decode (PNG and JPEG "
                       "only); convert it to PNG or JPEG");
    // No texture draws from it (an extension's alternative, or unused): read past, silently.
    const Scene scene = loadEdited(withImage("data:image/webp;base64,UklGRg==", false));
    EXPECT_EQ(triangles(scene), 1u);
    EXPECT_FALSE(warned(scene, "image"));
}

TEST(GltfLeniency, ASceneNamingAMissingNodeSaysSo) {
    EXPECT_EQ(errorOf([](json& m) {
                  m["scenes"][0]["nodes"] = {0, 5};
              }),
              prefix + "scenes[0]: node 5 does not exist (the file has 1 nodes); fix the "
                       "scene's nodes");
}

TEST(GltfLeniency, WhatIsReadButNotDrawnIsSaidOnce) {
    const Scene scene = loadEdited([](json& m) {
        m["meshes"][0]["primitives"][0]["targets"] = json::parse(R"([{"POSITION": 0}])");
        m["meshes"][0]["weights"] = {0.5};
        m["materials"] = json::parse(R"([{"extensions": {"KHR_materials_clearcoat":
            {"clearcoatFactor": 1}}, "emissiveTexture": {"index": 0, "extensions":
            {"KHR_texture_transform": {"scale": [2, 2]}}}}])");
        m["textures"] = json::parse(R"([{}])");
        m["meshes"][0]["primitives"][0]["material"] = 0;
        m["meshes"][0]["primitives"].push_back(
            json::parse(R"({"attributes": {"POSITION": 0}, "mode": 0})"));
    });
    EXPECT_EQ(triangles(scene), 1u);
    for (const char* text : {"meshes[0] has morph targets, which shadelab does not draw",
                             "materials[0]: KHR_materials_clearcoat is not drawn",
                             "materials[0]: KHR_texture_transform is not drawn",
                             "meshes[0].primitives[1] draws points or lines"}) {
        EXPECT_TRUE(warned(scene, text)) << text;
    }
}

} // namespace
} // namespace shadelab::scene

// Issue 31, point 6: the work a model costs is in proportion to its file. A count the file
// cannot hold is refused from the count, before anything of that size is allocated.
namespace shadelab::scene {
namespace {

long peakKilobytes() {
    rusage usage{};
    ::getrusage(RUSAGE_SELF, &usage);
    return usage.ru_maxrss;
}

TEST(ProportionalWork, AGltfAccessorOfABillionElementsInATinyFileIsRefusedUnallocated) {
    const long before = peakKilobytes();
    const std::string error = errorOf([](json& m) { m["accessors"][0]["count"] = 1000000000; });
    EXPECT_EQ(error, "meshes[0].primitives[0], POSITION, accessors[0]: reads 1000000000 elements "
                     "past the end of its bufferView (36 bytes); fix its count or byteOffset");
    EXPECT_LT(peakKilobytes() - before, 64 * 1024); // 10^9 vertices would be 12 GB of floats
}

TEST(ProportionalWork, AnObjFaceNamingAVertexFarPastTheFileIsRefusedUnallocated) {
    const Folder folder;
    std::ofstream(folder.dir / "far.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99999999\n";
    const long before = peakKilobytes();
    try {
        parseScene(R"({"camera": {"eye": [0, 0, 3], "target": [0, 0, 0]},
            "objects": [{"mesh": {"file": "far.obj"}, "material": {}}]})",
                   "m.json", folder.dir);
        ADD_FAILURE() << "loaded";
    } catch (const SceneError& e) {
        EXPECT_NE(std::string(e.what()).find("line 4"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("99999999"), std::string::npos) << e.what();
    }
    EXPECT_LT(peakKilobytes() - before, 64 * 1024);
}

} // namespace
} // namespace shadelab::scene
