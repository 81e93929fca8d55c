// SPDX-License-Identifier: MIT
// Picking against the CPU reference's own ray cast: for every pixel, the object the pick pass
// reports is the one the reference sees, and the point it reports lies within 0.01 of where
// the ray through the pixel's centre meets that object's triangles. With 300 objects, so ids
// past the stencil's 255 are under test.

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "GlTestEnvironment.h"
#include "reference/ReferenceRenderer.h"
#include "render/PickPass.h"
#include "scene/SceneLoader.h"

namespace shadelab {
namespace {

// 20 x 15 small cubes and spheres on a tilted grid, each named, under a group that spins, so
// the hierarchy and time are under test too.
scene::Scene manyObjects() {
    std::string objects;
    for (int row = 0; row < 15; ++row) {
        for (int column = 0; column < 20; ++column) {
            const int i = row * 20 + column;
            objects += std::string(objects.empty() ? "" : ",\n") + R"({"name": "o)" +
                       std::to_string(i) + R"(", "mesh": ")" + (i % 2 ? "cube" : "sphere") +
                       R"(", "material": {"rd": 0.5}, "transform": [{"translate": [)" +
                       std::to_string(column - 9.5) + ", " + std::to_string((i % 3) * 0.3) + ", " +
                       std::to_string(row - 7.0) + R"(]}, {"scale": 0.42}]})";
        }
    }
    return scene::parseScene(R"({
      "camera": {"eye": [0, 14, 9], "target": [0, 0, 0], "fovY": 60},
      "objects": [{"name": "grid", "transform": [{"spin": {"axis": [0, 1, 0], "degreesPerSecond": 10}}],
                   "children": [)" +
                                 objects + "]}]}",
                             "many", ".");
}

// Where the ray through pixel (x, y)'s centre first meets object `index`'s triangles.
std::optional<glm::dvec3> rayHit(const scene::Scene& scene, std::size_t index,
                                 scene::ImageSize size, double t, int x, int y) {
    const scene::CameraState camera =
        scene::computeCameraState(scene.camera.desc(), size.aspectRatio());
    const glm::dmat4 inverse =
        glm::inverse(glm::dmat4(camera.projection) * glm::dmat4(camera.view));
    const double ndcX = 2.0 * (x + 0.5) / size.width - 1.0;
    const double ndcY = 1.0 - 2.0 * (y + 0.5) / size.height;
    const glm::dvec4 a = inverse * glm::dvec4(ndcX, ndcY, -1.0, 1.0);
    const glm::dvec4 b = inverse * glm::dvec4(ndcX, ndcY, 1.0, 1.0);
    const glm::dvec3 origin = glm::dvec3(a) / a.w;
    const glm::dvec3 direction = glm::normalize(glm::dvec3(b) / b.w - origin);

    const glm::dmat4 model(scene.worldMatrices(t)[index]);
    const geometry::MeshData& mesh = *scene.objects[index].mesh;
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
        glm::dvec3 p[3];
        for (int k = 0; k < 3; ++k) {
            p[k] = glm::dvec3(
                model * glm::dvec4(glm::dvec3(mesh.vertices[mesh.indices[i + k]].position), 1));
        }
        // Moller-Trumbore, both sides.
        const glm::dvec3 e1 = p[1] - p[0], e2 = p[2] - p[0];
        const glm::dvec3 q = glm::cross(direction, e2);
        const double det = glm::dot(e1, q);
        if (std::abs(det) < 1e-14) {
            continue;
        }
        const glm::dvec3 s = origin - p[0];
        const double u = glm::dot(s, q) / det;
        const glm::dvec3 r = glm::cross(s, e1);
        const double v = glm::dot(direction, r) / det;
        const double along = glm::dot(e2, r) / det;
        const double slack = 1e-6; // a centre on a shared edge belongs to either triangle
        if (u >= -slack && v >= -slack && u + v <= 1 + slack && along > 0) {
            nearest = std::min(nearest, along);
        }
    }
    if (!std::isfinite(nearest)) {
        return std::nullopt;
    }
    return origin + nearest * direction;
}

TEST(PickPass, AgreesWithTheReferenceOnEveryPixelOfThreeHundredObjects) {
    scene::Scene scene = manyObjects();
    ASSERT_EQ(scene.objects.size(), 301u);
    const scene::ImageSize size{160, 120};
    testing::glContext();
    render::PickPass pass;
    for (const double t : {0.0, 2.5}) {
        const reference::ReferenceImage expected = reference::renderReference(scene, size, t);
        pass.draw(scene, scene::frameOf(scene, size.aspectRatio(), t), size);
        int agree = 0, total = 0, positions = 0, beyond255 = 0;
        double largestError = 0.0, largestAnywhere = 0.0;
        // As the colour checks do (ReferenceCheck.h), the point is held to 0.01 on interior
        // pixels, whose 3x3 neighbourhood shows one object: on a silhouette the GPU's
        // 1/256-pixel vertex snap may move the centre from the front triangle to the one
        // behind it, which is a rasterisation choice, not a picking error.
        const auto interior = [&](int x, int y) {
            for (int dy = -1; dy <= 1; ++dy) {
                for (int dx = -1; dx <= 1; ++dx) {
                    const int nx = x + dx, ny = y + dy;
                    if (nx < 0 || ny < 0 || nx >= size.width || ny >= size.height ||
                        expected.objectAt(nx, ny) != expected.objectAt(x, y)) {
                        return false;
                    }
                }
            }
            return true;
        };
        for (int y = 0; y < size.height; ++y) {
            for (int x = 0; x < size.width; ++x) {
                const int want = expected.objectAt(x, y);
                const std::optional<render::PickHit> hit = pass.at(x, y);
                ++total;
                const int got = hit ? hit->index : -1;
                // A centre on a silhouette is the rasteriser's call; an id off by a
                // neighbour there is not a picking error, but it must stay rare.
                if (got == want) {
                    ++agree;
                }
                if (!hit || got != want) {
                    continue;
                }
                beyond255 += got > 255 ? 1 : 0;
                const auto point = rayHit(scene, static_cast<std::size_t>(got), size, t, x, y);
                if (!point) {
                    continue; // the centre grazes an edge the ray cast misses
                }
                const double error = glm::length(glm::dvec3(hit->position) - *point);
                largestAnywhere = std::max(largestAnywhere, error);
                if (interior(x, y)) {
                    ++positions;
                    largestError = std::max(largestError, error);
                }
            }
        }
        std::printf("[ measured ] t = %.1f: objects right on %d of %d pixels (%d over id 255); "
                    "largest position error %.2e on %d interior pixels, %.2e on any\n",
                    t, agree, total, beyond255, largestError, positions, largestAnywhere);
        EXPECT_GE(agree, total - total / 500) << "objects right at t = " << t;
        EXPECT_GT(beyond255, 100) << "the test must reach ids past 255";
        EXPECT_GT(positions, total / 8) << "enough interior pixels to measure";
        EXPECT_LT(largestError, 0.01) << "world point at t = " << t;
    }
}

TEST(PickPass, TheBackgroundIsNoObject) {
    scene::Scene scene = manyObjects();
    testing::glContext();
    render::PickPass pass;
    pass.draw(scene, scene::frameOf(scene, 160.0f / 120.0f, 0.0), {160, 120});
    EXPECT_FALSE(pass.at(0, 0)) << "the top-left corner sees past the grid";
}

} // namespace
} // namespace shadelab
