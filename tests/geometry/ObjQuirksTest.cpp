// SPDX-License-Identifier: MIT
// The exporter quirks of issue 21, as scripts/make-obj-quirks.py writes them
// (tests/data/obj-quirks): each is read as tinyobjloader and assimp read it, with one warning
// line a kind, and the concave polygons are covered exactly (triangulated area = polygon area).

#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "geometry/Meshes.h"
#include "geometry/ObjText.h"
#include "geometry/RegularFile.h"

namespace shadelab::geometry {
namespace {

const std::filesystem::path quirks = SHADELAB_OBJ_QUIRKS_DIR;

struct Loaded {
    MeshData mesh;
    std::vector<std::string> warnings;
};

Loaded load(const std::string& name, ObjNormals normals = ObjNormals::File) {
    Loaded out;
    const ObjText text = sanitizeObj(readRegularFile(quirks / name, maxObjFileBytes));
    out.mesh = loadObj(text, {.normals = normals}, &out.warnings);
    return out;
}

double area(const MeshData& mesh) {
    double sum = 0.0;
    for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
        const glm::vec3 a = mesh.vertices[mesh.indices[i]].position;
        const glm::vec3 b = mesh.vertices[mesh.indices[i + 1]].position;
        const glm::vec3 c = mesh.vertices[mesh.indices[i + 2]].position;
        const glm::vec3 n = glm::cross(b - a, c - a);
        EXPECT_GT(n.z, 0.0f) << "every triangle faces +z, as the polygon is wound";
        sum += 0.5 * glm::length(n);
    }
    return sum;
}

void expectAllNormals(const MeshData& mesh, glm::vec3 normal) {
    for (const Vertex& v : mesh.vertices) {
        EXPECT_NEAR(glm::distance(v.normal, normal), 0.0f, 1e-6f);
    }
}

TEST(ObjQuirks, ADanglingVnFallsBackToFaceNormalsWithOneWarning) {
    const Loaded file = load("dangling-vn.obj");
    EXPECT_EQ(file.mesh.triangleCount(), 8u);
    expectAllNormals(file.mesh, {0, 0, 1});
    ASSERT_EQ(file.warnings.size(), 1u);
    EXPECT_EQ(file.warnings[0], "4 faces use a normal (vn) that the file does not define or that "
                                "is not three finite numbers, the first at line 20; they get "
                                "face normals");
    // Flat and smooth normals never read the file's: no warning, the same picture.
    EXPECT_TRUE(load("dangling-vn.obj", ObjNormals::Flat).warnings.empty());
    const Loaded smooth = load("dangling-vn.obj", ObjNormals::Smooth);
    EXPECT_TRUE(smooth.warnings.empty());
    expectAllNormals(smooth.mesh, {0, 0, 1});
}

TEST(ObjQuirks, ANanVnCostsOnlyTheFacesThatUseIt) {
    const Loaded file = load("nan-vn.obj");
    EXPECT_EQ(file.mesh.triangleCount(), 4u);
    expectAllNormals(file.mesh, {0, 0, 1}); // the file's (0, 0, 1), and the face normal
    ASSERT_EQ(file.warnings.size(), 1u);
    EXPECT_EQ(file.warnings[0].substr(0, 60),
              "1 face uses a normal (vn) that the file does not define or t");
    EXPECT_NE(file.warnings[0].find("the first at line 11; it gets face normals"),
              std::string::npos)
        << file.warnings[0];
}

TEST(ObjQuirks, ADanglingVtGivesThatFaceUvZero) {
    const Loaded file = load("dangling-vt.obj");
    EXPECT_EQ(file.mesh.triangleCount(), 2u);
    for (const Vertex& v : file.mesh.vertices) {
        EXPECT_EQ(v.uv, glm::vec2(0.0f));
        EXPECT_FALSE(std::isnan(v.tangent.x));
    }
    ASSERT_EQ(file.warnings.size(), 1u);
    EXPECT_EQ(file.warnings[0], "1 face uses a texture coordinate (vt) that the file does not "
                                "define or that is not finite numbers, the first at line 9; it "
                                "gets uv (0, 0)");
}

TEST(ObjQuirks, CrOnlyAndBomWithCrlfReadAsLf) {
    for (const char* name : {"cr-only.obj", "bom-crlf.obj"}) {
        const Loaded file = load(name);
        EXPECT_EQ(file.mesh.triangleCount(), 3u) << name;
        EXPECT_TRUE(file.warnings.empty()) << name;
        EXPECT_NEAR(area(file.mesh), 2.0 + 0.8, 1e-5) << name; // the quad and the triangle
    }
    // Line numbers count CR, LF and CRLF alike.
    try {
        sanitizeObj("v 0 0 0\rv 1 0 0\r\nv 0 1 0\nv x 0 0\r");
        FAIL() << "a bad number loaded";
    } catch (const std::runtime_error& e) {
        EXPECT_EQ(std::string(e.what()), "line 4: 'x' is not a number");
    }
}

TEST(ObjQuirks, Utf16IsNamed) {
    try {
        load("utf16.obj");
        FAIL() << "a UTF-16 file loaded";
    } catch (const std::runtime_error& e) {
        EXPECT_EQ(std::string(e.what()),
                  "the file is UTF-16 text; save it as UTF-8 (or ASCII) and try again");
    }
    // Big-endian, and without a byte-order mark.
    EXPECT_THROW(sanitizeObj(std::string("\0v\0 \0"
                                         "1",
                                         6)),
                 std::runtime_error);
    // A file of zero bytes is not UTF-16: it has no triangles.
    EXPECT_NO_THROW(sanitizeObj(std::string(100, '\0')));
}

TEST(ObjQuirks, TheConcaveSevenGonCoversItsAreaAsTheHandTriangulationDoes) {
    const Loaded polygon = load("concave-7gon.obj");
    const Loaded known = load("concave-7gon-known.obj");
    EXPECT_EQ(polygon.mesh.triangleCount(), 5u);
    EXPECT_NEAR(area(polygon.mesh), 8.4 * 0.36 * 0.5, 1e-5);
    EXPECT_NEAR(area(known.mesh), 8.4 * 0.36 * 0.5, 1e-5);
    EXPECT_TRUE(polygon.warnings.empty());
}

TEST(ObjQuirks, TheHundredGonCoversItsArea) {
    const Loaded polygon = load("polygon-100.obj");
    const Loaded fan = load("polygon-100-known.obj");
    EXPECT_LE(polygon.mesh.triangleCount(), 98u);
    EXPECT_NEAR(area(polygon.mesh), area(fan.mesh), 1e-5);
    // 50 kites around the centre: 100 triangles of 0.5 * 0.9 * 0.55 * sin(pi / 50) each.
    EXPECT_NEAR(area(fan.mesh), 100 * 0.5 * 0.9 * 0.55 * std::sin(3.14159265358979 / 50), 1e-5);
}

} // namespace
} // namespace shadelab::geometry
