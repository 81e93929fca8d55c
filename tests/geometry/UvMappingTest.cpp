// SPDX-License-Identifier: MIT
// The texture coordinates of SCENE_FORMAT.md, pinned vertex by vertex, so a flipped image or a
// mirrored seam fails here before it reaches a picture.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include <gtest/gtest.h>

#include "geometry/Meshes.h"

namespace shadelab::geometry {
namespace {

constexpr float kTolerance = 1e-5f;

const Vertex& nearestTo(const MeshData& mesh, const glm::vec3& position, const glm::vec3& normal) {
    const Vertex* best = &mesh.vertices.front();
    float bestScore = INFINITY;
    for (const Vertex& v : mesh.vertices) {
        const glm::vec3 d = v.position - position, n = v.normal - normal;
        const float score = d.x * d.x + d.y * d.y + d.z * d.z + n.x * n.x + n.y * n.y + n.z * n.z;
        if (score < bestScore) {
            bestScore = score;
            best = &v;
        }
    }
    return *best;
}

void expectUv(const Vertex& v, float u, float vv) {
    EXPECT_NEAR(v.uv.x, u, kTolerance)
        << "at " << v.position.x << "," << v.position.y << "," << v.position.z;
    EXPECT_NEAR(v.uv.y, vv, kTolerance)
        << "at " << v.position.x << "," << v.position.y << "," << v.position.z;
}

// u = atan2(x, z) / 2 pi in [0, 1) (1 on the seam's duplicate column), v = 1 - acos(y) / pi.
TEST(UvMapping, SphereFollowsTheFormula) {
    const MeshData sphere = makeSphere();
    for (const Vertex& v : sphere.vertices) {
        const glm::vec3& p = v.position;
        EXPECT_NEAR(v.uv.y, 1.0 - std::acos(std::clamp(p.y, -1.0f, 1.0f)) / std::numbers::pi,
                    kTolerance);
        if (std::abs(p.y) > 0.9999f) {
            continue; // u is arbitrary at the poles
        }
        double u = std::atan2(p.x, p.z) / (2.0 * std::numbers::pi);
        u = u < 0.0 ? u + 1.0 : u;
        // The seam's duplicate column carries u = 1 where the formula gives 0.
        const double got = v.uv.x > 0.999f && u < 0.001 ? v.uv.x - 1.0 : v.uv.x;
        EXPECT_NEAR(got, u, 1e-5);
    }
}

TEST(UvMapping, SphereLandmarks) {
    const MeshData sphere = makeSphere({.slices = 48, .stacks = 32});
    expectUv(nearestTo(sphere, {0, 1, 0}, {0, 1, 0}), nearestTo(sphere, {0, 1, 0}, {0, 1, 0}).uv.x,
             1.0f); // north pole: top row
    expectUv(nearestTo(sphere, {0, -1, 0}, {0, -1, 0}),
             nearestTo(sphere, {0, -1, 0}, {0, -1, 0}).uv.x,
             0.0f);                                                   // south pole: bottom row
    expectUv(nearestTo(sphere, {1, 0, 0}, {1, 0, 0}), 0.25f, 0.5f);   // +x: a quarter round
    expectUv(nearestTo(sphere, {-1, 0, 0}, {-1, 0, 0}), 0.75f, 0.5f); // -x: three quarters
    expectUv(nearestTo(sphere, {0, 0, -1}, {0, 0, -1}), 0.5f, 0.5f);  // -z: half way
}

// u = (x + 1) / 2, v = (1 - z) / 2: seen from above with -z up, the image is upright.
TEST(UvMapping, PlaneIsUprightFromAbove) {
    const MeshData plane = makePlane();
    const glm::vec3 up(0, 1, 0);
    expectUv(nearestTo(plane, {-1, 0, -1}, up), 0, 1); // far left: the image's top left
    expectUv(nearestTo(plane, {1, 0, -1}, up), 1, 1);
    expectUv(nearestTo(plane, {-1, 0, 1}, up), 0, 0);
    expectUv(nearestTo(plane, {1, 0, 1}, up), 1, 0);
}

// Each face spans the image, upright seen from outside with +y up; the top face with -z up,
// the bottom face with +z up. Corner by corner: (top-left, bottom-right) of each face as seen.
TEST(UvMapping, CubeFacesAreUprightFromOutside) {
    const MeshData cube = makeCube();
    struct Face {
        glm::vec3 normal, topLeft, bottomRight;
    };
    const Face faces[] = {
        {{0, 0, 1}, {-1, 1, 1}, {1, -1, 1}},    // +z, seen from +z: +x to the right
        {{0, 0, -1}, {1, 1, -1}, {-1, -1, -1}}, // -z, seen from -z: -x to the right
        {{1, 0, 0}, {1, 1, 1}, {1, -1, -1}},    // +x, seen from +x: -z to the right
        {{-1, 0, 0}, {-1, 1, -1}, {-1, -1, 1}}, // -x, seen from -x: +z to the right
        {{0, 1, 0}, {-1, 1, -1}, {1, 1, 1}},    // +y, from above with -z up
        {{0, -1, 0}, {-1, -1, 1}, {1, -1, -1}}, // -y, from below with +z up
    };
    for (const Face& f : faces) {
        expectUv(nearestTo(cube, f.topLeft, f.normal), 0, 1);
        expectUv(nearestTo(cube, f.bottomRight, f.normal), 1, 0);
    }
}

// An OBJ keeps its vt as written, and a mesh without any gets (0, 0).
TEST(UvMapping, ObjKeepsItsUvs) {
    const std::filesystem::path dir = std::filesystem::temp_directory_path();
    const std::filesystem::path withUv = dir / "shadelab-uv-test.obj";
    const std::filesystem::path withoutUv = dir / "shadelab-no-uv-test.obj";
    std::ofstream(withUv) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0.25 0.75\nvt 2 -1\nvt 0.5 0.5\n"
                             "f 1/1 2/2 3/3\n";
    std::ofstream(withoutUv) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    const MeshData a = loadObj(withUv);
    const MeshData b = loadObj(withoutUv);
    std::filesystem::remove(withUv);
    std::filesystem::remove(withoutUv);
    expectUv(nearestTo(a, {0, 0, 0}, a.vertices[0].normal), 0.25f, 0.75f);
    expectUv(nearestTo(a, {1, 0, 0}, a.vertices[0].normal), 2.0f, -1.0f);
    expectUv(nearestTo(a, {0, 1, 0}, a.vertices[0].normal), 0.5f, 0.5f);
    for (const Vertex& v : b.vertices) {
        expectUv(v, 0, 0);
    }
}

} // namespace
} // namespace shadelab::geometry
