// SPDX-License-Identifier: MIT
// Reading the built-in meshes' parametric forms and the `bezier` step from scene files: the
// happy path, sharing, and one located line for every mistake.

#include <string>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "scene/SceneLoader.h"

namespace shadelab::scene {
namespace {

std::string sceneWith(const std::string& object) {
    return "{\n  \"camera\": {\"eye\": [0, 0, 5], \"target\": [0, 0, 0]},\n  \"objects\": [\n    " +
           object + "\n  ]\n}\n";
}
std::string withMesh(const std::string& mesh) {
    return sceneWith(R"({"mesh": )" + mesh + R"(, "material": {}})");
}
std::string withBezier(const std::string& bezier) {
    return sceneWith(R"({"mesh": "cube", "material": {}, "transform": [{"bezier": )" + bezier +
                     "}]}");
}

// "LINE:COLUMN" of the first `needle` in `text`.
std::string at(const std::string& text, const std::string& needle) {
    const std::size_t offset = text.find(needle);
    if (offset == std::string::npos) {
        ADD_FAILURE() << "test bug: " << needle << " not in the scene text";
        return "?";
    }
    std::size_t line = 1, column = 1;
    for (std::size_t i = 0; i < offset; ++i) {
        column = text[i] == '\n' ? 1 : column + 1;
        line += text[i] == '\n' ? 1 : 0;
    }
    return std::to_string(line) + ":" + std::to_string(column);
}

void expectError(const std::string& text, const std::string& needle, const std::string& path,
                 std::initializer_list<std::string> fragments) {
    std::string message;
    try {
        parseScene(text, "t.json", ".");
        ADD_FAILURE() << "loaded, but an error was expected:\n" << text;
        return;
    } catch (const SceneError& error) {
        message = error.what();
    }
    const std::string prefix = "t.json:" + at(text, needle) + ": " + path + ": ";
    EXPECT_EQ(message.substr(0, prefix.size()), prefix) << message;
    for (const std::string& fragment : fragments) {
        EXPECT_NE(message.find(fragment), std::string::npos)
            << "'" << fragment << "' not in " << message;
    }
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

TEST(MeshReader, EveryBuiltinNameLoadsWithItsDefaultCount) {
    const std::vector<std::pair<std::string, std::size_t>> expected{
        {"cylinder", 128}, {"cone", 64}, {"torus", 2304}, {"icosphere", 1280}, {"teapot", 4032}};
    for (const auto& [name, triangles] : expected) {
        const Scene scene = parseScene(withMesh("\"" + name + "\""), "t.json", ".");
        EXPECT_EQ(scene.objects[0].mesh->triangleCount(), triangles) << name;
    }
    for (const std::string plant : {"tree", "bush"}) {
        const Scene scene = parseScene(withMesh("\"" + plant + "\""), "t.json", ".");
        EXPECT_GT(scene.objects[0].mesh->triangleCount(), 100u) << plant;
        EXPECT_EQ(scene.objects[0].meshLabel, plant + " seed 1");
    }
}

TEST(MeshReader, ParametricFormsSetTheTessellation) {
    auto triangles = [](const std::string& mesh) {
        return parseScene(withMesh(mesh), "t.json", ".").objects[0].mesh->triangleCount();
    };
    EXPECT_EQ(triangles(R"({"type": "torus", "rings": 10, "sides": 6})"), 120u);
    EXPECT_EQ(triangles(R"({"type": "cylinder", "slices": 8, "capped": false})"), 16u);
    EXPECT_EQ(triangles(R"({"type": "cone", "slices": 8})"), 16u);
    EXPECT_EQ(triangles(R"({"type": "icosphere", "subdivisions": 1})"), 80u);
    EXPECT_EQ(triangles(R"({"type": "teapot", "tessellation": 2})"), 240u);
    EXPECT_LE(triangles(R"({"type": "tree", "seed": 7})"), 1500u);
    EXPECT_LE(triangles(R"({"type": "bush", "seed": 4000000000})"), 800u);
}

TEST(MeshReader, SameDescriptionSharedDifferentSeedNot) {
    const Scene scene = parseScene(sceneWith(R"({"mesh": "tree", "material": {}},
        {"mesh": {"type": "tree", "seed": 1}, "material": {}},
        {"mesh": {"type": "tree", "seed": 2}, "material": {}},
        {"mesh": {"type": "torus", "majorRadius": 0.75}, "material": {}},
        {"mesh": "torus", "material": {}})"),
                                   "t.json", ".");
    EXPECT_EQ(scene.objects[0].mesh, scene.objects[1].mesh);
    EXPECT_NE(scene.objects[1].mesh, scene.objects[2].mesh);
    EXPECT_EQ(scene.objects[3].mesh, scene.objects[4].mesh);
}

TEST(MeshReader, OutOfRangeAndUnknownParametersAreLocated) {
    std::string text = withMesh(R"({"type": "icosphere", "subdivisions": 9})");
    expectError(text, "9}", "objects[0].mesh.subdivisions", {"must be in [0, 7], got 9"});
    text = withMesh(R"({"type": "torus", "rings": 2})");
    expectError(text, "2}", "objects[0].mesh.rings", {"must be in [3, 4096], got 2"});
    text = withMesh(R"({"type": "torus", "minorRadius": 0.8})");
    expectError(text, "0.8", "objects[0].mesh.minorRadius", {"must be less than majorRadius"});
    text = withMesh(R"({"type": "torus", "majorRadius": -1})");
    expectError(text, "-1", "objects[0].mesh.majorRadius", {"must be > 0, got -1"});
    text = withMesh(R"({"type": "teapot", "tessellation": 1})");
    expectError(text, "1}", "objects[0].mesh.tessellation", {"must be in [2, 64], got 1"});
    text = withMesh(R"({"type": "tree", "seed": -3})");
    expectError(text, "-3", "objects[0].mesh.seed", {"must be in [0, 4294967295], got -3"});
    text = withMesh(R"({"type": "tree", "seed": 1.5})");
    expectError(text, "1.5", "objects[0].mesh.seed", {"must be a whole number"});
    text = withMesh(R"({"type": "cylinder", "capped": "yes"})");
    expectError(text, "\"yes\"", "objects[0].mesh.capped", {"expected true or false"});
    text = withMesh(R"({"type": "torus", "ring": 4})");
    expectError(text, "\"ring\"", "objects[0].mesh.ring",
                {"unknown key in a torus mesh", "did you mean 'rings'?"});
    text = withMesh(R"({"type": "bush", "slices": 4})");
    expectError(text, "\"slices\"", "objects[0].mesh.slices",
                {"unknown key in a bush mesh", "valid keys here are: 'type', 'seed'"});
    try {
        parseScene(text, "t.json", ".");
    } catch (const SceneError& error) {
        EXPECT_EQ(std::string(error.what()).find("did you mean"), std::string::npos)
            << "'slices' is nothing like 'seed' (scene/Suggestions.h)";
    }
    text = withMesh(R"("teapott")");
    expectError(text, "\"teapott\"", "objects[0].mesh", {"did you mean 'teapot'?", "'icosphere'"});
}

// "normals" and "creaseDegrees" of a file mesh: read before the file, so these need none.
TEST(MeshReader, BadNormalsOptionsAreLocated) {
    std::string text = withMesh(R"({"file": "v.obj", "normals": "smoth"})");
    expectError(text, "\"smoth\"", "objects[0].mesh.normals",
                {"unknown normals value 'smoth'", "did you mean 'smooth'?", "'file', 'flat'"});
    text = withMesh(R"({"file": "v.obj", "normals": "smooth", "creaseDegrees": 200})");
    expectError(text, "200", "objects[0].mesh.creaseDegrees", {"180", "got 200"});
    text = withMesh(R"({"file": "v.obj", "normals": "smooth", "creaseDegrees": -5})");
    expectError(text, "-5", "objects[0].mesh.creaseDegrees", {"got -5"});
    text = withMesh(R"({"file": "v.obj", "creaseDegrees": 30})");
    expectError(text, "\"creaseDegrees\"", "objects[0].mesh.creaseDegrees",
                {"applies only to smooth normals", "\"normals\": \"smooth\""});
    text = withMesh(R"({"file": "v.obj", "normal": "smooth"})");
    expectError(text, "\"normal\"", "objects[0].mesh.normal", {"did you mean 'normals'?"});
}

// The vase scene's model is found among the binary's files, read once per kind of normals.
TEST(MeshReader, TheBuiltinVaseLoadsItsEmbeddedModelWithSmoothNormals) {
    const Scene scene = loadBuiltinScene("vase");
    ASSERT_EQ(scene.objects.size(), 3u);
    const auto& faceted = scene.objects[1].mesh;
    const auto& smooth = scene.objects[2].mesh;
    ASSERT_TRUE(faceted && smooth);
    EXPECT_NE(faceted, smooth) << "other normals, another mesh";
    EXPECT_EQ(faceted->triangleCount(), smooth->triangleCount());
    // Faceted: three vertices a triangle. Smooth: shared across the facets, split at creases.
    EXPECT_EQ(faceted->vertices.size(), 3 * faceted->triangleCount());
    EXPECT_LT(smooth->vertices.size(), faceted->vertices.size() / 3);
}

// A face that read past a bad `vn` gives the scene one warning line, naming the mesh file,
// once however many objects share the mesh; a clean file gives none.
TEST(MeshReader, AnObjReadPastABadNormalLeavesOneWarning) {
    const auto load = [](const std::string& file) {
        const std::string object = R"({"mesh": {"file": ")" + file + R"("}, "material": {}})";
        return scene::parseScene(R"({"camera": {"eye": [0, 0, 3], "target": [0, 0, 0]},
                                     "objects": [)" +
                                     object + "," + object + "]}",
                                 "w.json", SHADELAB_OBJ_QUIRKS_DIR);
    };
    const scene::Scene scene = load("dangling-vn.obj");
    ASSERT_EQ(scene.meshWarnings.size(), 1u);
    EXPECT_EQ(scene.meshWarnings[0].rfind("mesh file ", 0), 0u);
    EXPECT_NE(scene.meshWarnings[0].find("dangling-vn.obj: 4 faces use a normal (vn)"),
              std::string::npos)
        << scene.meshWarnings[0];
    EXPECT_TRUE(load("concave-7gon.obj").meshWarnings.empty());
}

TEST(BezierReader, ReadsPointsPeriodLoopAndAlign) {
    const Scene scene = parseScene(
        withBezier(R"({"points": [[0, 0, 0], [1, 0, 0], [2, 0, 0], [3, 0, 0]], "period": 4,
                      "loop": false, "align": true})"),
        "t.json", ".");
    const Transform& transform = scene.objects[0].transform;
    EXPECT_TRUE(transform.isDynamic());
    EXPECT_NEAR(transform.matrix(2.0)[3].x, 1.5f, 1e-6f);
    EXPECT_NEAR(transform.matrix(40.0)[3].x, 3.0f, 1e-6f); // clamped at the end
    // Aligned: +z turns to the path's direction, +x.
    EXPECT_NEAR(glm::dot(glm::vec3(transform.matrix(1.0)[2]), glm::vec3(1, 0, 0)), 1.0f, 1e-6f);
    const Scene looped = parseScene(
        withBezier(R"({"points": [[0, 0, 0], [1, 0, 0], [2, 0, 0], [3, 0, 0]], "period": 4})"),
        "t.json", ".");
    EXPECT_NEAR(looped.objects[0].transform.matrix(5.0)[3].x, 0.75f, 1e-5f);
    EXPECT_EQ(glm::mat3(looped.objects[0].transform.matrix(1.0)), glm::mat3(1.0f));
}

TEST(BezierReader, MistakesAreLocated) {
    std::string text = withBezier(R"({"points": [[0, 0, 0], [1, 0, 0], [2, 0, 0], [3, 0, 0],
                                                 [4, 0, 0]], "period": 1})");
    expectError(text, "[[0", "objects[0].transform[0].bezier.points",
                {"3n + 1 control points", "has 5", "use 4 or 7"});
    text = withBezier(R"({"points": [[0, 0, 0], [1, 0, 0]], "period": 1})");
    expectError(text, "[[0", "objects[0].transform[0].bezier.points", {"has 2", "add points"});
    text = withBezier(R"({"points": [[0, 0, 0], [1, 0, 0], [2, 0, 0], [3, 0, 0]], "period": 0})");
    expectError(text, "0}", "objects[0].transform[0].bezier.period", {"must be > 0, got 0"});
    text = withBezier(R"({"points": [[0, 0, 0], [1, 0, 0], [2, 0, 0], [3, 0, 0]], "period": -2})");
    expectError(text, "-2", "objects[0].transform[0].bezier.period", {"must be > 0, got -2"});
    text = withBezier(R"({"points": [[0, 0, 0], [1, 0, 0], [2, 0, 0], [3, 0, 0]]})");
    expectError(text, "{\"points\"", "objects[0].transform[0].bezier",
                {"missing required key 'period'"});
    text = withBezier(R"({"points": [[0, 0, 0], [1, 0], [2, 0, 0], [3, 0, 0]], "period": 1})");
    expectError(text, "[1, 0]", "objects[0].transform[0].bezier.points[1]", {});
    text = withBezier(R"({"points": "curve", "period": 1})");
    expectError(text, "\"curve\"", "objects[0].transform[0].bezier.points", {"expected a list"});
    text = withBezier(
        R"({"points": [[0, 0, 0], [1, 0, 0], [2, 0, 0], [3, 0, 0]], "period": 1, "loop": 1})");
    expectError(text, "1}", "objects[0].transform[0].bezier.loop", {"expected true or false"});
    text = withBezier(
        R"({"points": [[0, 0, 0], [1, 0, 0], [2, 0, 0], [3, 0, 0]], "period": 1, "alignn": true})");
    expectError(text, "\"alignn\"", "objects[0].transform[0].bezier.alignn",
                {"unknown key in a bezier step", "did you mean 'align'?"});
    text = withBezier(R"([[0, 0, 0]])");
    expectError(text, "[[0", "objects[0].transform[0].bezier", {"expected an object"});
    text = sceneWith(R"({"mesh": "cube", "material": {}, "transform": [{"bezeir": {}}]})");
    expectError(text, "\"bezeir\"", "objects[0].transform[0].bezeir", {"did you mean 'bezier'?"});
}

} // namespace
} // namespace shadelab::scene
