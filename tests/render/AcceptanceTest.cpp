// SPDX-License-Identifier: MIT
// The lecture's acceptance tests.
//   Test 1: four spheres around a light at the origin, h = 40: ambient, diffuse and specular on
//           every sphere, and the four spheres are rotations of one another.
//   Test 2: a light behind a sphere, h = 1: no specular light shines through.
//   Test 3: at 1280x720, 720x1280 and 500x500 a sphere stays round (width/height within 2%).

#include <algorithm>
#include <cstdio>

#include <gtest/gtest.h>

#include "GlTestEnvironment.h"
#include "lighting/Registry.h"
#include "reference/ImageCompare.h"
#include "scene/SceneEdits.h"
#include "scene/SceneLoader.h"

namespace shadelab {
namespace {

int maxChannel(io::Rgba c) {
    return std::max({c.r, c.g, c.b});
}

TEST(LectureTest1, EverySphereShowsAmbientDiffuseAndSpecular) {
    scene::Scene scene = testing::builtin("four-spheres");
    ASSERT_EQ(scene.objects.size(), 4u);
    ASSERT_FLOAT_EQ(scene.materialOf(0).h, 40.0f);
    const scene::ImageSize size{256, 256};
    const io::Image gpu = render::renderOffscreen(testing::sharedRenderer(), scene, size);
    const reference::ReferenceImage cpu = reference::renderReference(scene, size);

    // ra = 0.1 (grey), Ia = 1: an ambient-only pixel is round(255 * 0.1) = 26 in every channel.
    // rd = (0.385, 0.647, 0.812): diffuse light can lift red to at most 0.1 + 0.385, 124/255,
    // so red above 200 can only come from the white specular highlight.
    const lighting::Material& m = scene.materialOf(0);
    const int ambientBlue = static_cast<int>(std::lround(255.0 * m.ra.b));
    for (int object = 0; object < 4; ++object) {
        int ambientOnly = 0, diffuse = 0, specular = 0;
        for (int y = 0; y < size.height; ++y) {
            for (int x = 0; x < size.width; ++x) {
                if (!reference::isInterior(cpu, x, y) || cpu.objectAt(x, y) != object) {
                    continue;
                }
                const io::Rgba c = gpu.at(x, y);
                if (std::abs(c.b - ambientBlue) <= 1) {
                    ++ambientOnly;
                } else if (c.r > 200) {
                    ++specular;
                } else if (c.b > ambientBlue + 20) {
                    ++diffuse;
                }
            }
        }
        std::printf("[ test 1 ] sphere %s: %d ambient-only, %d diffuse, %d specular pixels\n",
                    scene.objects[static_cast<std::size_t>(object)].name.c_str(), ambientOnly,
                    diffuse, specular);
        EXPECT_GT(ambientOnly, 50) << "sphere " << object << " has no unlit (ambient) side";
        EXPECT_GT(diffuse, 50) << "sphere " << object << " has no diffuse gradient";
        EXPECT_GT(specular, 2) << "sphere " << object << " has no specular highlight";
    }
}

TEST(LectureTest1, TheFourSpheresAreRotationsOfOneAnother) {
    // The camera looks straight down with up = -z, so a 90-degree turn of the world about y is a
    // 90-degree turn of a square image about its centre; pixel centres map onto pixel centres.
    scene::Scene scene = testing::builtin("four-spheres");
    const scene::ImageSize size{256, 256};
    const io::Image gpu = render::renderOffscreen(testing::sharedRenderer(), scene, size);
    const reference::ReferenceImage cpu = reference::renderReference(scene, size);
    int compared = 0, worst = 0;
    for (int y = 0; y < size.height; ++y) {
        for (int x = 0; x < size.width; ++x) {
            if (!reference::isInterior(cpu, x, y)) {
                continue;
            }
            const int rx = size.width - 1 - y, ry = x; // (x, y) turned by 90 degrees
            ASSERT_TRUE(reference::isInterior(cpu, rx, ry) || cpu.objectAt(rx, ry) >= 0)
                << "the turned pixel of (" << x << "," << y << ") is not on a sphere";
            const io::Rgba a = gpu.at(x, y), b = gpu.at(rx, ry);
            worst =
                std::max({worst, std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
            ++compared;
        }
    }
    std::printf("[ test 1 ] rotation symmetry over %d pixels: max difference %d/255\n", compared,
                worst);
    EXPECT_GT(compared, 8000);
    EXPECT_LE(worst, 2);
}

scene::Scene lightBehindSphere(const char* model) {
    return scene::parseScene(std::string(R"({
      "camera": {"eye": [0, 0, 5], "target": [0, 0, 0]},
      "lights": [{"type": "point", "position": [0, 0, -5]}],
      "objects": [{"mesh": "sphere", "material": {"model": ")") +
                                 model +
                                 R"(", "h": 1, "ra": 0.1, "rd": 0.8, "rs": 1}}]
    })",
                             "test-2", ".");
}

TEST(LectureTest2, NoSpecularShinesThroughASphereLitFromBehind) {
    // Seen from z = 5 only points with n.z > 1/5 are visible; the light at z = -5 lights only
    // n.z < -1/5. So every visible pixel must be exactly the ambient term: 0.1 -> 26/255.
    for (const char* model : {"phong", "blinn"}) {
        scene::Scene scene = lightBehindSphere(model);
        const scene::ImageSize size{96, 96};
        const io::Image gpu = render::renderOffscreen(testing::sharedRenderer(), scene, size);
        const reference::ReferenceImage cpu = reference::renderReference(scene, size);
        int pixels = 0, brighter = 0;
        for (int y = 0; y < size.height; ++y) {
            for (int x = 0; x < size.width; ++x) {
                if (cpu.objectAt(x, y) < 0) {
                    continue;
                }
                ++pixels;
                brighter += maxChannel(gpu.at(x, y)) > 26 ? 1 : 0;
            }
        }
        std::printf("[ test 2 ] %s: %d sphere pixels, %d brighter than ambient\n", model, pixels,
                    brighter);
        EXPECT_GT(pixels, 500);
        EXPECT_EQ(brighter, 0) << model << ": light leaks through to the far side";
    }
}

TEST(LectureTest3, ASphereStaysRoundAtAnyAspectRatio) {
    for (const scene::ImageSize size :
         {scene::ImageSize{1280, 720}, scene::ImageSize{720, 1280}, scene::ImageSize{500, 500}}) {
        scene::Scene scene = scene::parseScene(R"({
          "camera": {"eye": [0, 0, 6], "target": [0, 0, 0]},
          "lights": [{"type": "directional", "direction": [0, 0, -1]}],
          "objects": [{"mesh": {"type": "sphere", "slices": 96, "stacks": 48},
                       "material": {"model": "constant", "rd": 1}}]
        })",
                                               "test-3", ".");
        const io::Image gpu = render::renderOffscreen(testing::sharedRenderer(), scene, size);
        int minX = size.width, maxX = -1, minY = size.height, maxY = -1;
        for (int y = 0; y < size.height; ++y) {
            for (int x = 0; x < size.width; ++x) {
                if (gpu.at(x, y).r > 127) {
                    minX = std::min(minX, x);
                    maxX = std::max(maxX, x);
                    minY = std::min(minY, y);
                    maxY = std::max(maxY, y);
                }
            }
        }
        const double width = maxX - minX + 1, height = maxY - minY + 1;
        std::printf("[ test 3 ] %dx%d: sphere %.0f x %.0f pixels, ratio %.4f\n", size.width,
                    size.height, width, height, width / height);
        ASSERT_GT(width, 50.0);
        EXPECT_NEAR(width / height, 1.0, 0.02);
    }
}

} // namespace
} // namespace shadelab
