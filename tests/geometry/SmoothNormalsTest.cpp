// SPDX-License-Identifier: MIT
// "normals": "smooth" for OBJ files: angle-weighted vertex normals with a crease angle
// (geometry/SmoothNormals.h). A cube keeps its faces, a fine sphere turns radial, and the
// weights are the corner angles, checked on a configuration computed by hand.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>
#include <tuple>

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#include <glm/trigonometric.hpp>

#include "geometry/Meshes.h"
#include "geometry/ObjText.h"

namespace shadelab::geometry {
namespace {

MeshData load(const std::string& text, ObjNormals normals, float crease = defaultCreaseDegrees) {
    return loadObj(sanitizeObj(text), ObjOptions{.normals = normals, .creaseDegrees = crease});
}

const std::string cube = "v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\n"
                         "v -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\n"
                         "f 1 4 3 2\nf 5 6 7 8\nf 1 5 8 4\nf 2 3 7 6\nf 1 2 6 5\nf 4 8 7 3\n";

TEST(SmoothNormals, ACubeWithA30DegreeCreaseKeepsItsSixFaceNormalsAtEachCorner) {
    const MeshData mesh = load(cube, ObjNormals::Smooth, 30.0f);
    ASSERT_EQ(mesh.triangleCount(), 12u);
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
        const glm::vec3 p0 = mesh.vertices[mesh.indices[t * 3]].position;
        const glm::vec3 p1 = mesh.vertices[mesh.indices[t * 3 + 1]].position;
        const glm::vec3 p2 = mesh.vertices[mesh.indices[t * 3 + 2]].position;
        const glm::vec3 face = glm::normalize(glm::cross(p1 - p0, p2 - p0));
        for (int k = 0; k < 3; ++k) {
            const glm::vec3 n = mesh.vertices[mesh.indices[t * 3 + k]].normal;
            EXPECT_NEAR(glm::dot(n, face), 1.0f, 1e-6f) << "triangle " << t << " corner " << k;
        }
    }
    // Each of the 8 corners has three normals, one per face that meets there: 24 vertices.
    std::set<std::tuple<float, float, float, float, float, float>> distinct;
    for (const Vertex& v : mesh.vertices) {
        distinct.emplace(v.position.x, v.position.y, v.position.z, v.normal.x, v.normal.y,
                         v.normal.z);
    }
    EXPECT_EQ(distinct.size(), 24u);
    // With a crease above 90 degrees the corners round off instead: one normal a corner.
    const MeshData round = load(cube, ObjNormals::Smooth, 100.0f);
    for (const Vertex& v : round.vertices) {
        EXPECT_NEAR(glm::dot(v.normal, glm::normalize(v.position)), 1.0f, 1e-5f);
    }
}

std::string sphereObj(int slices, int stacks) {
    std::ostringstream out;
    out.precision(9);
    for (int i = 0; i <= stacks; ++i) {
        const double phi = glm::pi<double>() * i / stacks;
        // Exactly 0 at the poles, so each pole is one point that every slice shares.
        const double ring = i == 0 || i == stacks ? 0.0 : std::sin(phi);
        for (int j = 0; j < slices; ++j) {
            const double theta = 2.0 * glm::pi<double>() * j / slices;
            out << "v " << ring * std::sin(theta) << ' ' << std::cos(phi) << ' '
                << ring * std::cos(theta) << '\n';
        }
    }
    const auto at = [slices](int i, int j) { return i * slices + (j % slices) + 1; };
    for (int i = 0; i < stacks; ++i) {
        for (int j = 0; j < slices; ++j) {
            // Counter-clockwise from outside: down the meridian, then along the parallel.
            out << "f " << at(i, j) << ' ' << at(i + 1, j) << ' ' << at(i + 1, j + 1) << ' '
                << at(i, j + 1) << '\n';
        }
    }
    return out.str();
}

// The largest angle, in degrees, between a vertex normal and the sphere's radial one.
double largestAngleToRadial(const MeshData& mesh) {
    double worst = 0.0;
    for (const Vertex& v : mesh.vertices) {
        const double cosine =
            glm::dot(glm::dvec3(v.normal), glm::normalize(glm::dvec3(v.position)));
        worst = std::max(worst, glm::degrees(std::acos(std::min(cosine, 1.0))));
    }
    return worst;
}

TEST(SmoothNormals, AFinelyTessellatedSphereGetsNearlyRadialNormals) {
    const double worst = largestAngleToRadial(load(sphereObj(96, 48), ObjNormals::Smooth));
    std::printf("[ measured ] 96x48 sphere: largest angle to the radial normal %.4f deg\n", worst);
    EXPECT_LT(worst, 0.5);
    // Without "smooth" the same file keeps its facets: 3.75 degree steps show in every normal.
    EXPECT_GT(largestAngleToRadial(load(sphereObj(96, 48), ObjNormals::File)), 1.0);
}

// At the origin meet one triangle with a 90 degree corner, in z = 0 (normal +z), and two thin
// ones in x = 0 (normal +x) with corners atan(0.2) and atan(0.4) - atan(0.2) there, so the
// two together weigh atan(0.4) = 0.3805064 rad against pi / 2 = 1.5707963 rad.
// Angle-weighted: normalize(0.3805064, 0, 1.5707963), length 1.6162259, = (0.2354288, 0,
// 0.9718915). (By area it would be normalize(0.2, 0, 0.5) = (0.3713907, 0, 0.9284767); unweighted
// normalize(2, 0, 1) = (0.894, 0, 0.447).)
TEST(SmoothNormals, TheWeightsAreTheCornerAngles) {
    const std::string fan = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 1 0.2\nv 0 1 0.4\n"
                            "f 1 2 3\nf 1 3 4\nf 1 4 5\n";
    const MeshData mesh = load(fan, ObjNormals::Smooth, 180.0f);
    int seen = 0;
    for (const Vertex& v : mesh.vertices) {
        if (v.position == glm::vec3(0.0f)) {
            EXPECT_NEAR(v.normal.x, 0.2354288f, 1e-5f);
            EXPECT_NEAR(v.normal.y, 0.0f, 1e-6f);
            EXPECT_NEAR(v.normal.z, 0.9718915f, 1e-5f);
            ++seen;
        }
    }
    EXPECT_EQ(seen, 1) << "the three corners at the origin agree, so they share one vertex";
    // With a crease below 90 degrees the big triangle keeps its own normal there.
    const MeshData creased = load(fan, ObjNormals::Smooth, 30.0f);
    std::set<std::tuple<float, float, float>> atOrigin;
    for (const Vertex& v : creased.vertices) {
        if (v.position == glm::vec3(0.0f)) {
            atOrigin.emplace(v.normal.x, v.normal.y, v.normal.z);
        }
    }
    EXPECT_EQ(atOrigin, (std::set<std::tuple<float, float, float>>{{0, 0, 1}, {1, 0, 0}}));
}

TEST(SmoothNormals, SmoothReplacesTheFilesNormalsAndFlatIgnoresThem) {
    // A quad whose file normals lean towards +x: "file" keeps them, the others do not.
    const std::string quad = "v -1 0 -1\nv -1 0 1\nv 1 0 1\nv 1 0 -1\nvn 1 1 0\n"
                             "f 1//1 2//1 3//1 4//1\n";
    for (const Vertex& v : load(quad, ObjNormals::File).vertices) {
        EXPECT_NEAR(v.normal.x, std::sqrt(0.5f), 1e-6f);
    }
    for (ObjNormals normals : {ObjNormals::Smooth, ObjNormals::Flat}) {
        for (const Vertex& v : load(quad, normals).vertices) {
            EXPECT_EQ(v.normal, glm::vec3(0, 1, 0));
        }
    }
}

} // namespace
} // namespace shadelab::geometry
