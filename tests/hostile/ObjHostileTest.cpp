// SPDX-License-Identifier: MIT
// Hostile OBJ files, read by the loader in-process: issue 12, items 2 and 6, and issue 21's
// larger polygon cap and file-size budget. The suite runs as the CTest case hostile.obj under
// bounded.sh (CMakeLists.txt): quadratic time or memory fails there.

#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "HostileSupport.h"
#include "geometry/Meshes.h"
#include "geometry/ObjText.h"
#include "scene/SceneLoader.h"

namespace shadelab::hostile {
namespace {

// -- OBJ files -------------------------------------------------------------------------

const std::string triangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";

std::string objScene(const std::string& file) {
    return sceneWith(R"([{"mesh": {"file": ")" + file + R"("}, "material": {}}])");
}

TEST(Obj, MtllibReadsOnlyRegularFilesInsideTheModelsFolder) {
    ScratchDir dir;
    ASSERT_EQ(::mkfifo((dir.path() / "fifo.mtl").c_str(), 0600), 0);
    // A FIFO would hang, /dev/zero would never end: each is refused at once, in one line.
    dir.write("fifo.obj", "mtllib fifo.mtl\nusemtl x\n" + triangle + "f 1 2 3\n");
    expectMessage(loadError(objScene("fifo.obj"), dir.path()),
                  "bad.json:2:31: objects[0].mesh.file: ",
                  {"line 1: material library 'fifo.mtl' is not a regular file (a FIFO)"});
    dir.write("zero.obj", "mtllib /dev/zero\nusemtl x\n" + triangle + "f 1 2 3\n");
    expectMessage(loadError(objScene("zero.obj"), dir.path()),
                  "bad.json:2:31: objects[0].mesh.file: ",
                  {"material library '/dev/zero' is an absolute path"});
    dir.write("up.obj", "mtllib ../../../../../../dev/zero\n" + triangle + "f 1 2 3\n");
    expectMessage(loadError(objScene("up.obj"), dir.path()),
                  "bad.json:2:31: objects[0].mesh.file: ", {"lies outside the model's folder"});
    // "materials": "scene" reads no library at all.
    const scene::Scene scene = scene::parseScene(
        sceneWith(R"([{"mesh": {"file": "fifo.obj", "materials": "scene"}, "material": {}}])"),
        "bad.json", dir.path());
    EXPECT_EQ(scene.objects.at(0).mesh->indices.size(), 3u);
}

TEST(Obj, AModelOfMorePartsThanTheObjectsBudgetIsRefusedBeforeTheyAreMade) {
    ScratchDir dir;
    std::string text = triangle;
    for (int i = 0; i < 10001; ++i) {
        text += "usemtl m" + std::to_string(i) + "\nf 1 2 3\n";
    }
    dir.write("parts.obj", text);
    expectMessage(loadError(objScene("parts.obj"), dir.path()),
                  "bad.json:2:22: objects[0].mesh: ", {"10001 objects", "SHADELAB_MAX_OBJECTS"});
}

TEST(Obj, VertexWeightsNeverReachTheParser) {
    // `vw 0 1e10 1` made tinyobjloader convert 1e10 to int (UB); such lines are dropped.
    const geometry::ObjText obj = geometry::sanitizeObj(triangle + "vw 0 1e10 1\nf 1 2 3\n");
    EXPECT_EQ(obj.text.find("vw"), std::string::npos);
    EXPECT_EQ(geometry::loadObj(obj).indices.size(), 3u);
}

TEST(Obj, APolygonOverTheCapIsRefusedBeforeTriangulation) {
    ScratchDir dir;
    std::string text = triangle;
    std::string face = "f";
    for (std::size_t i = 0; i <= geometry::maxPolygonVertices; ++i) {
        face += i % 3 == 0 ? " 1" : i % 3 == 1 ? " 2" : " 3";
    }
    dir.write("big.obj", text + face + "\n");
    expectMessage(loadError(objScene("big.obj"), dir.path()),
                  "bad.json:2:31: objects[0].mesh.file: ",
                  {"cannot load mesh file", "line 4: a face has 65537 vertices, more than "
                                            "the 65536 allowed"});
}

// A file of the worst polygons at the cap: random corners (crossing themselves everywhere),
// each 65 536 of them. The file's triangulation budget bounds the whole load; the CTest case's
// time bound fails it otherwise (docs/security.md gives the measured figure).
TEST(Obj, ManyHostilePolygonsAtTheCapLoadInBoundedTime) {
    std::string text;
    unsigned seed = 7;
    for (int i = 0; i < 65536; ++i) {
        seed = seed * 1103515245u + 12345u;
        const unsigned x = seed >> 16;
        seed = seed * 1103515245u + 12345u;
        text += "v " + std::to_string(x) + " " + std::to_string(seed >> 16) + " 0\n";
    }
    std::string face = "f";
    for (int i = 1; i <= 65536; ++i) {
        face += " " + std::to_string(i);
    }
    for (int k = 0; k < 12; ++k) {
        text += face + "\n";
    }
    const auto start = std::chrono::steady_clock::now();
    std::vector<std::string> warnings;
    const geometry::MeshData mesh = geometry::loadObj(geometry::sanitizeObj(text), {}, &warnings);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("12 random 65536-gons (%zu bytes): %zu triangles in %.2f s\n", text.size(),
                mesh.triangleCount(), seconds);
    EXPECT_LE(mesh.triangleCount(), 12u * 65534u);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_EQ(warnings[0], "12 faces are polygons that cross themselves (or too intricate to "
                           "clip), the first at line 65537; they get triangles that may overlap");
}

TEST(Obj, PolygonAtTheLimitLoads) {
    std::string text;
    std::string face = "f";
    for (std::size_t i = 0; i < geometry::maxPolygonVertices; ++i) {
        text += "v " + std::to_string(std::cos(i * 0.098)) + " " +
                std::to_string(std::sin(i * 0.098)) + " 0\n";
        face += " " + std::to_string(i + 1);
    }
    const geometry::ObjText obj = geometry::sanitizeObj(text + face + "\n");
    EXPECT_EQ(obj.triangles, geometry::maxPolygonVertices - 2);
}

TEST(Obj, NumbersAndIndicesOutOfRangeAreRefused) {
    const auto error = [](const std::string& text) {
        try {
            geometry::sanitizeObj(text);
        } catch (const std::runtime_error& e) {
            return std::string(e.what());
        }
        return std::string("loaded");
    };
    EXPECT_EQ(error("v 1e39 0 0\n"),
              "line 1: '1e39' is out of range; coordinates must be finite and below 3.4e38");
    EXPECT_EQ(error(triangle + "f 1 2 99999999999\n"),
              "line 4: index '99999999999' is out of range; OBJ indices count from 1 (or back "
              "from -1)");
    EXPECT_EQ(error("v 0 0 nan\n"), "line 1: 'nan' is out of range; coordinates must be finite "
                                    "and below 3.4e38");
    EXPECT_EQ(error("v 0 0\n"), "line 1: 'v' needs 3 numbers");
    EXPECT_EQ(error(triangle + "f 1 2\n"), "line 4: a face needs at least 3 vertices, got 2");
}

TEST(Obj, FileSizeIsCappedBeforeReading) {
    ScratchDir dir;
    const std::filesystem::path file = dir.write("huge.obj", "");
    std::filesystem::resize_file(file, geometry::maxObjFileBytes + 1); // sparse: costs no disk
    expectMessage(loadError(objScene("huge.obj"), dir.path()),
                  "bad.json:2:31: objects[0].mesh.file: mesh file ",
                  {"huge.obj is larger than 64 MiB, the limit for an OBJ file; raise it with "
                   "the environment variable SHADELAB_MAX_OBJ_BYTES=N (bytes)"});
    // The limit is a budget like the others: raised, the same file is read (and found empty).
    ::setenv("SHADELAB_MAX_OBJ_BYTES", std::to_string(geometry::maxObjFileBytes + 1).c_str(), 1);
    const std::string raised = loadError(objScene("huge.obj"), dir.path());
    ::unsetenv("SHADELAB_MAX_OBJ_BYTES");
    expectMessage(raised, "bad.json:2:31: objects[0].mesh.file: cannot load mesh file ",
                  {"no triangles with area"});
}

} // namespace
} // namespace shadelab::hostile
