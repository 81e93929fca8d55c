// SPDX-License-Identifier: MIT
// The procedural meshes: counts, winding, normals and tangents.

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "geometry/Meshes.h"

namespace shadelab::geometry {
namespace {

// Every triangle must wind counter-clockwise seen from outside: its geometric normal agrees
// with its vertex normals.
void expectOutwardWinding(const MeshData& mesh) {
    for (std::size_t i = 0; i < mesh.indices.size(); i += 3) {
        const Vertex& a = mesh.vertices[mesh.indices[i]];
        const Vertex& b = mesh.vertices[mesh.indices[i + 1]];
        const Vertex& c = mesh.vertices[mesh.indices[i + 2]];
        const glm::vec3 face = glm::cross(b.position - a.position, c.position - a.position);
        ASSERT_GT(glm::length(face), 0.0f) << "degenerate triangle " << i / 3;
        EXPECT_GT(glm::dot(face, a.normal + b.normal + c.normal), 0.0f) << "triangle " << i / 3;
    }
}

void expectUnitOrthogonalFrames(const MeshData& mesh) {
    for (const Vertex& v : mesh.vertices) {
        EXPECT_NEAR(glm::length(v.normal), 1.0f, 1e-5f);
        EXPECT_NEAR(glm::length(v.tangent), 1.0f, 1e-5f);
        EXPECT_NEAR(glm::dot(v.normal, v.tangent), 0.0f, 1e-5f);
    }
}

TEST(Sphere, DefaultHasTheLecturesTriangleCount) {
    const MeshData sphere = makeSphere();
    EXPECT_EQ(sphere.triangleCount(), 2880u);
    expectOutwardWinding(sphere);
    expectUnitOrthogonalFrames(sphere);
}

TEST(Sphere, SlicesAndStacksSetTheTessellation) {
    const MeshData sphere = makeSphere({.slices = 8, .stacks = 4});
    EXPECT_EQ(sphere.triangleCount(), 2u * 8u * 3u);
    expectOutwardWinding(sphere);
    EXPECT_THROW(makeSphere({.slices = 2, .stacks = 4}), std::invalid_argument);
}

TEST(Sphere, PositionsAreOnTheUnitSphereAndTangentsFollowTheRule) {
    for (const Vertex& v : makeSphere().vertices) {
        EXPECT_NEAR(glm::length(v.position), 1.0f, 1e-5f);
        const glm::vec3 rule(v.normal.z, 0.0f, -v.normal.x);
        if (glm::length(rule) > 1e-3f) {
            EXPECT_NEAR(glm::dot(glm::normalize(rule), v.tangent), 1.0f, 1e-5f);
        }
    }
}

TEST(PlaneCubeTriangle, WindOutwardWithUnitFrames) {
    for (const MeshData& mesh : {makePlane(), makeCube(), makeTriangle()}) {
        expectOutwardWinding(mesh);
        expectUnitOrthogonalFrames(mesh);
    }
    EXPECT_EQ(makePlane().triangleCount(), 2u);
    EXPECT_EQ(makeCube().triangleCount(), 12u);
    EXPECT_EQ(makeTriangle().triangleCount(), 1u);
}

TEST(Tangents, FallbackIsCrossOfUpAndNormal) {
    EXPECT_EQ(fallbackTangent({0, 0, 1}), glm::vec3(1, 0, 0));
    EXPECT_EQ(fallbackTangent({0, 1, 0}), glm::vec3(1, 0, 0)); // degenerate case
    const glm::vec3 t = fallbackTangent({1, 0, 0});
    EXPECT_NEAR(t.z, -1.0f, 1e-6f);
}

} // namespace
} // namespace shadelab::geometry

namespace shadelab::geometry {
namespace {

std::filesystem::path writeObj(const std::string& name, const std::string& text) {
    const std::filesystem::path path = std::filesystem::temp_directory_path() / name;
    std::ofstream(path) << text;
    return path;
}

TEST(ObjLoader, LoadsTrianglesWithTangentsFromUvs) {
    const auto path = writeObj("shadelab-quad.obj", "v -1 0 -1\nv -1 0 1\nv 1 0 1\nv 1 0 -1\n"
                                                    "vt 0 0\nvt 0 1\nvt 1 1\nvt 1 0\n"
                                                    "f 1/1 2/2 3/3 4/4\n");
    const MeshData mesh = loadObj(path);
    EXPECT_EQ(mesh.triangleCount(), 2u);
    expectOutwardWinding(mesh);
    for (const Vertex& v : mesh.vertices) {
        EXPECT_NEAR(v.tangent.x, 1.0f, 1e-5f); // dP/du runs along +x
    }
}

TEST(ObjLoader, AVertexIndexThatTheFileNeverDefinesIsAnError) {
    const auto path = writeObj("shadelab-bad-index.obj", "v 0 0 0\nv 1 0 0\nf 1 2 300000\n");
    try {
        loadObj(path);
        FAIL() << "an out-of-range vertex index loaded";
    } catch (const std::runtime_error& e) {
        EXPECT_EQ(std::string(e.what()), "line 3: the face uses vertex 300000, but the file "
                                         "defines 2");
    }
}

TEST(ObjLoader, FacesWithoutAreaAreDropped) {
    const auto path = writeObj("shadelab-degenerate.obj",
                               "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 4\n");
    const MeshData mesh = loadObj(path);
    EXPECT_EQ(mesh.triangleCount(), 1u);
    for (const Vertex& v : mesh.vertices) {
        EXPECT_FALSE(std::isnan(v.normal.x));
    }
    const auto flat =
        writeObj("shadelab-all-degenerate.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n");
    EXPECT_THROW(loadObj(flat), std::runtime_error);
}

} // namespace
} // namespace shadelab::geometry
