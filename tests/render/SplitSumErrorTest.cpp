// SPDX-License-Identifier: MIT
// What the split sum leaves out (docs/lighting.md, "Environment light"): Cook-Torrance's
// specular reflection of the sky integrated whole, by brute force, against the split sum's two
// factors each integrated by brute force, over the directions a sphere shows the eye, as
// 8-bit sRGB values. The GL tests compare the GPU with the split sum; this measures how far
// the split sum itself is from the whole integral: the same near a mirror, where both factors
// are exact, and beyond the project's threshold from m = 0.25 on.

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "lighting/Evaluate.h"
#include "lighting/Registry.h"
#include "reference/EnvironmentIntegrals.h"
#include "scene/SceneLoader.h"

namespace shadelab {
namespace {

int encoded(double linear) {
    const double c = std::clamp(linear, 0.0, 1.0);
    const double s = c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
    return static_cast<int>(std::lround(255.0 * s));
}

struct SplitError {
    double fractionWithin2 = 0.0;
    int maxDifference = 0;
};

// Normals over the half of a sphere that faces the eye along +z, 24 x 24 of them.
SplitError measure(const scene::Sky& sky, const lighting::Material& material) {
    const reference::EnvironmentIntegrals integrals(sky, 1.0, 1024);
    int within = 0, count = 0, largest = 0;
    const glm::dvec3 V(0.0, 0.0, 1.0);
    for (int j = 0; j < 24; ++j) {
        for (int i = 0; i < 24; ++i) {
            const double x = (i + 0.5) / 12.0 - 1.0, y = (j + 0.5) / 12.0 - 1.0;
            if (x * x + y * y > 0.97) {
                continue; // the silhouette, where N.V is 0
            }
            const glm::dvec3 N(x, y, std::sqrt(1.0 - x * x - y * y));
            const lighting::SurfacePoint point = lighting::makeSurfacePoint(N, {1, 0, 0}, V);
            const glm::dvec3 split = integrals.term(material, point);
            const glm::dvec3 whole = integrals.unsplitCookTorrance(material, point);
            int d = 0;
            for (int c = 0; c < 3; ++c) {
                d = std::max(d, std::abs(encoded(split[c]) - encoded(whole[c])));
            }
            within += d <= 2 ? 1 : 0;
            largest = std::max(largest, d);
            ++count;
        }
    }
    return {static_cast<double>(within) / count, largest};
}

lighting::Material copper(float roughness) {
    lighting::Material m;
    m.model = *lighting::findModel("cook-torrance");
    m.distribution = lighting::Distribution::Ggx;
    m.rd = glm::vec3(0.0f); // a metal: no diffuse, so only the specular term is compared
    m.f0 = glm::vec3(0.95f, 0.64f, 0.54f);
    m.roughness = roughness;
    return m;
}

TEST(SplitSum, ItsDistanceFromTheWholeIntegral) {
    const scene::Scene scene = scene::parseScene(R"({
      "camera": {"eye": [0, 0, 3], "target": [0, 0, 0]},
      "sky": {"cubemap": {"px": "textures/sky-px.png", "nx": "textures/sky-nx.png",
                          "py": "textures/sky-py.png", "ny": "textures/sky-ny.png",
                          "pz": "textures/sky-pz.png", "nz": "textures/sky-nz.png"}},
      "objects": [{"mesh": "sphere", "material": {}}]
    })",
                                                 "split", "", scene::loader::AssetSource::Embedded);
    scene::Sky gradient;
    gradient.zenith = glm::vec3(0.15f, 0.35f, 0.85f);
    gradient.horizon = glm::vec3(0.9f, 0.85f, 0.75f);
    gradient.nadir = glm::vec3(0.25f, 0.2f, 0.15f);
    for (const auto& [name, sky] :
         {std::pair<const char*, const scene::Sky*>{"gradient", &gradient},
          {"cubemap", &*scene.sky}}) {
        for (float m : {0.01f, 0.1f, 0.25f, 0.5f, 0.75f}) {
            const SplitError e = measure(*sky, copper(m));
            std::printf("[ split sum ] %-8s copper GGX m = %.2f: %.1f%% within 2/255, max %d/255\n",
                        name, m, 100.0 * e.fractionWithin2, e.maxDifference);
            if (m < 0.02f) {
                // Near a mirror both factors are exact, so the two integrators must agree.
                EXPECT_GE(e.fractionWithin2, 0.995) << name;
                EXPECT_LE(e.maxDifference, 8) << name;
            } else if (m >= 0.25f) {
                // Beyond the project's threshold: why the reference integrates the split sum's
                // factors (docs/lighting.md), not the whole integral, to hold the GPU to.
                EXPECT_GT(e.maxDifference, 8) << name << " m = " << m;
            }
        }
    }
}

} // namespace
} // namespace shadelab
