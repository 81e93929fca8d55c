// SPDX-License-Identifier: MIT
// Properties every model must have, checked over many random and hand-picked degenerate
// configurations: finite output, Helmholtz reciprocity where the registry claims it (and its
// absence where it does not), nothing but A from a light behind the surface, and T/B use that
// matches the registry's needsTangents.

#include <algorithm>
#include <array>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "TestSupport.h"
#include "lighting/Evaluate.h"
#include "lighting/Models.h"

namespace shadelab::lighting {
namespace {

using namespace test;

class Sampler {
public:
    explicit Sampler(std::uint64_t seed) : rng_(seed) {}

    double uniform(double lo, double hi) { return std::uniform_real_distribution<>(lo, hi)(rng_); }
    std::size_t index(std::size_t n) {
        return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng_);
    }

    glm::dvec3 onSphere() {
        const double z = uniform(-1.0, 1.0);
        const double phi = uniform(0.0, 2.0 * pi);
        const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
        return {r * std::cos(phi), r * std::sin(phi), z};
    }

    // Half the frames are the canonical one, where a cosine given to direction() comes out of
    // the dot product exactly (0 stays 0); the others are random orthonormal frames.
    Frame frame() {
        if (index(2) == 0) {
            return Frame{kN, kT, kB, kN, kN};
        }
        const glm::dvec3 n = onSphere();
        glm::dvec3 t = glm::cross(n, onSphere());
        while (glm::dot(t, t) < 1e-6) {
            t = glm::cross(n, onSphere());
        }
        t = glm::normalize(t);
        return Frame{n, t, glm::cross(n, t), n, n};
    }

    // A unit vector at the given cosine from f.N, at a random azimuth.
    glm::dvec3 direction(const Frame& f, double cosine) {
        const double sine = std::sqrt(std::max(0.0, 1.0 - cosine * cosine));
        const double phi = uniform(0.0, 2.0 * pi);
        return cosine * f.N + sine * (std::cos(phi) * f.T + std::sin(phi) * f.B);
    }

    // Cosines that stress the guards: exactly 0, either side of 0 at many scales, and 1.
    double specialCosine() {
        static constexpr std::array values{
            0.0,   1e-300, -1e-300, 1e-200, -1e-200, 1e-30,     -1e-30,   1e-16, -1e-16,
            1e-12, -1e-12, 1e-9,    -1e-9,  1e-7,    -1e-7,     1e-6,     -1e-6, 1e-4,
            -1e-4, 1e-2,   -1e-2,   1.0,    -1.0,    1 - 1e-16, 1 - 1e-9, 0.5,   -0.5};
        return values[index(values.size())];
    }

    double cosine() { return index(2) == 0 ? specialCosine() : uniform(-1.0, 1.0); }

private:
    std::mt19937_64 rng_;
};

// One configuration: a frame with L and V filled in, mixing random and degenerate cases.
Frame degenerateOrRandom(Sampler& s) {
    Frame f = s.frame();
    f.L = s.direction(f, s.cosine());
    switch (s.index(6)) {
    case 0:
        f.V = -f.L; // H undefined
        break;
    case 1:
        f.V = f.L;
        break;
    case 2:
        f.V = 2.0 * glm::dot(f.N, f.L) * f.N - f.L; // the mirror direction
        break;
    case 3: {
        // L and V on opposite sides just above (or on, or under) the horizon: L + V is tiny
        // and points along N.
        const double c = s.specialCosine();
        f.L = s.direction(f, c);
        const glm::dvec3 tangential = f.L - glm::dot(f.N, f.L) * f.N;
        f.V = c * f.N - tangential;
        break;
    }
    default:
        f.V = s.direction(f, s.cosine());
        break;
    }
    return f;
}

// Materials at the edges of, and a little beyond, the documented parameter ranges.
std::vector<Material> extremeMaterials() {
    std::vector<Material> out;
    out.push_back(Material{});
    auto add = [&](auto change) {
        Material m;
        change(m);
        out.push_back(m);
    };
    add([](Material& m) { m.h = 0.0f; });
    add([](Material& m) { m.h = 1e4f; });
    add([](Material& m) { m.roughness = 0.0f; });
    add([](Material& m) { m.roughness = 1e-9f; });
    add([](Material& m) {
        m.roughness = 1e-9f;
        m.distribution = Distribution::Ggx;
    });
    add([](Material& m) { m.distribution = Distribution::Ggx; });
    add([](Material& m) {
        m.roughness = 1.0f;
        m.distribution = Distribution::Ggx;
    });
    add([](Material& m) { m.roughness = 10.0f; });
    add([](Material& m) { m.f0 = glm::vec3(0.0f); });
    add([](Material& m) { m.f0 = glm::vec3(1.0f); });
    add([](Material& m) { m.smoothness = 0.0f; });
    add([](Material& m) { m.smoothness = 1.0f; });
    add([](Material& m) {
        m.smoothness = 1.0f;
        m.metalness = 1.0f;
    });
    add([](Material& m) {
        m.smoothness = 0.999f;
        m.transparency = 1.0f;
    });
    add([](Material& m) { m.metalness = 1.0f; });
    add([](Material& m) { m.alphaX = m.alphaY = 0.0f; });
    add([](Material& m) {
        m.alphaX = 1e-9f;
        m.alphaY = 1.0f;
    });
    add([](Material& m) { m.nu = m.nv = 0.0f; });
    add([](Material& m) {
        m.nu = 0.0f;
        m.nv = 1e6f;
    });
    add([](Material& m) { m.nu = m.nv = 1e4f; });
    add([](Material& m) {
        m.rs = glm::vec3(0.0f);
        m.rd = glm::vec3(1.0f);
    });
    add([](Material& m) {
        m.rs = glm::vec3(0.0f, 0.5f, 1.0f);
        m.rd = glm::vec3(0.0f);
        m.ra = glm::vec3(0.0f);
    });
    return out;
}

constexpr int kSamplesPerModel = 120000;

TEST(Properties, EveryModelIsFiniteAndNonNegativeEverywhere) {
    const std::vector<Material> materials = extremeMaterials();
    for (const ModelInfo& info : models()) {
        Sampler s(0x5eed + info.name.size());
        int failures = 0;
        for (int i = 0; i < kSamplesPerModel && failures < 10; ++i) {
            Material m = materials[static_cast<std::size_t>(i) % materials.size()];
            m.model = *findModel(info.name);
            const Frame f = degenerateOrRandom(s);
            const glm::dvec3 c = info.reflect(m, f);
            const bool ok = isFinite(c) && c.x >= 0.0 && c.y >= 0.0 && c.z >= 0.0;
            if (!ok) {
                ++failures;
                ADD_FAILURE() << info.name << " material #" << i % materials.size() << " gives ("
                              << c.x << ", " << c.y << ", " << c.z
                              << ") at N.L = " << glm::dot(f.N, f.L)
                              << ", N.V = " << glm::dot(f.N, f.V)
                              << ", L.V = " << glm::dot(f.L, f.V);
            }
            const SurfacePoint point{f.N, f.T, f.B, f.V};
            const std::array lights{LightSample{f.L, glm::dvec3(1.0)}};
            EXPECT_TRUE(isFinite(evaluate(m, point, lights, glm::dvec3(1.0))));
        }
    }
}

TEST(Properties, LightBehindGivesZero) {
    const std::vector<Material> materials = extremeMaterials();
    for (const ModelInfo& info : models()) {
        if (!info.usesLights) {
            continue; // constant: C = rd whatever the lights; WorkedValues checks it
        }
        Sampler s(0xbe41d + info.name.size());
        for (int i = 0; i < kSamplesPerModel; ++i) {
            Material m = materials[static_cast<std::size_t>(i) % materials.size()];
            m.model = *findModel(info.name);
            Frame f = degenerateOrRandom(s);
            // Reflect L into the lower hemisphere, or onto the horizon; N.L <= 0 is not lit.
            double nDotL = glm::dot(f.N, f.L);
            if (nDotL > 0.0) {
                f.L -= 2.0 * nDotL * f.N;
                nDotL = glm::dot(f.N, f.L);
            }
            if (nDotL > 0.0) {
                continue; // rounding put it back above; nothing to test
            }
            const glm::dvec3 c = info.reflect(m, f);
            if (c != glm::dvec3(0.0)) {
                ADD_FAILURE() << info.name << " gives (" << c.x << ", " << c.y << ", " << c.z
                              << ") with N.L = " << nDotL << ", N.V = " << glm::dot(f.N, f.V);
                break;
            }
        }
    }
}

// The models whose specular term LIGHTING.md puts under [lit and seen] keep only their diffuse
// term when the eye is below the horizon (N.V <= 0): rd (N.L)+ for Cook-Torrance and Ward, and
// nothing at all for Ashikhmin-Shirley, whose diffuse term is under the same guard.
TEST(Properties, UnseenKeepsOnlyTheGuardedTerms) {
    const std::vector<Material> materials = extremeMaterials();
    for (std::string_view name : {"cook-torrance", "ward", "ashikhmin-shirley"}) {
        const ModelInfo& info = model(*findModel(name));
        Sampler s(0x5ee + name.size());
        for (int i = 0; i < 20000; ++i) {
            Material m = materials[static_cast<std::size_t>(i) % materials.size()];
            m.model = *findModel(name);
            Frame f = s.frame();
            f.L = s.direction(f, s.uniform(0.0, 1.0));
            f.V = s.direction(f, i % 7 == 0 ? 0.0 : -s.uniform(0.0, 1.0));
            if (glm::dot(f.N, f.V) > 0.0) {
                continue;
            }
            const glm::dvec3 diffuse = name == "ashikhmin-shirley"
                                           ? glm::dvec3(0.0)
                                           : glm::dvec3(m.rd) * std::max(glm::dot(f.N, f.L), 0.0);
            ASSERT_EQ(info.reflect(m, f), diffuse) << name << " at N.V = " << glm::dot(f.N, f.V);
        }
    }
}

// The BRDF is c / (N.L) (LIGHTING.md's brightness convention, up to the constant pi). The
// registry's models all fold the diffuse term into c, so the whole of c / (N.L) is compared.
struct Asymmetry {
    double worst = 0.0; // largest |f(L,V) - f(V,L)| / max(|f(L,V)|, |f(V,L)|, tiny)
    glm::dvec3 L{}, V{};
};

Asymmetry reciprocityError(const ModelInfo& info, const Material& m, Sampler& s, int samples,
                           double minCosine) {
    Asymmetry out;
    for (int i = 0; i < samples; ++i) {
        Frame f = s.frame();
        const bool tiny = s.index(10) == 0; // some pairs very near the horizon
        const double cl = tiny ? std::pow(10.0, s.uniform(-12.0, -3.0)) : s.uniform(minCosine, 1.0);
        const double cv = s.uniform(minCosine, 1.0);
        f.L = s.direction(f, cl);
        f.V = s.direction(f, cv);
        const double nl = glm::dot(f.N, f.L);
        const double nv = glm::dot(f.N, f.V);
        if (nl <= 0.0 || nv <= 0.0) {
            continue;
        }
        Frame swapped = f;
        std::swap(swapped.L, swapped.V);
        const glm::dvec3 forward = info.reflect(m, f) / nl;
        const glm::dvec3 backward = info.reflect(m, swapped) / nv;
        for (int k = 0; k < 3; ++k) {
            const double scale = std::max({std::abs(forward[k]), std::abs(backward[k]), 1e-12});
            const double error = std::abs(forward[k] - backward[k]) / scale;
            if (error > out.worst) {
                out = Asymmetry{error, f.L, f.V};
            }
        }
    }
    return out;
}

std::vector<Material> reciprocityMaterials() {
    std::vector<Material> out(4);
    out[1].rd = glm::vec3(0.9f, 0.1f, 0.4f);
    out[1].rs = glm::vec3(0.2f, 0.7f, 0.5f);
    out[1].roughness = 0.6f;
    out[1].f0 = glm::vec3(0.9f, 0.5f, 0.1f);
    out[1].alphaX = 0.3f;
    out[1].alphaY = 0.05f;
    out[1].nu = 1000.0f;
    out[1].nv = 3.0f;
    out[1].smoothness = 0.8f;
    out[1].metalness = 0.5f;
    out[1].h = 5.0f;
    out[2] = out[1];
    out[2].distribution = Distribution::Ggx;
    out[3].roughness = 0.05f;
    out[3].distribution = Distribution::Ggx;
    out[3].rs = glm::vec3(0.5f);
    return out;
}

TEST(Properties, ReciprocalModelsObeyHelmholtz) {
    for (const ModelInfo& info : models()) {
        if (!info.reciprocal) {
            continue;
        }
        for (Material m : reciprocityMaterials()) {
            m.model = *findModel(info.name);
            Sampler s(0x4e1 + info.name.size());
            const Asymmetry a = reciprocityError(info, m, s, 20000, 1e-4);
            EXPECT_LT(a.worst, 1e-9)
                << info.name << " at L = (" << a.L.x << ", " << a.L.y << ", " << a.L.z << "), V = ("
                << a.V.x << ", " << a.V.y << ", " << a.V.z << ")";
        }
    }
}

// The same harness must see an asymmetry where there is one: the models not flagged reciprocal
// really are not (so the flag is not merely conservative, and the test above can fail).
TEST(Properties, NonReciprocalModelsAreDetected) {
    for (const ModelInfo& info : models()) {
        if (info.reciprocal || !info.usesLights) {
            continue;
        }
        Material m = reciprocityMaterials()[1];
        m.model = *findModel(info.name);
        Sampler s(0x4e1 + info.name.size());
        EXPECT_GT(reciprocityError(info, m, s, 2000, 0.05).worst, 1e-3) << info.name;
    }
}

// A model without lights has no BRDF: c = rd does not depend on L at all, and rd / (N.L) is not
// symmetric, so it cannot claim reciprocity.
TEST(Properties, ModelsWithoutLightsAreNotFlaggedReciprocal) {
    for (const ModelInfo& info : models()) {
        if (!info.usesLights) {
            EXPECT_FALSE(info.reciprocal) << info.name;
        }
    }
}

// needsTangents is true exactly for the models whose c changes when T and B turn about N.
TEST(Properties, TangentUseMatchesRegistry) {
    Material base = reciprocityMaterials()[1];
    for (const ModelInfo& info : models()) {
        Material m = base;
        m.model = *findModel(info.name);
        Sampler s(0x7a9 + info.name.size());
        double largestChange = 0.0;
        for (int i = 0; i < 2000; ++i) {
            Frame f = s.frame();
            f.L = s.direction(f, s.uniform(0.05, 1.0));
            f.V = s.direction(f, s.uniform(0.05, 1.0));
            Frame turned = f;
            const double angle = s.uniform(0.1, 3.0);
            turned.T = std::cos(angle) * f.T + std::sin(angle) * f.B;
            turned.B = glm::cross(f.N, turned.T);
            const glm::dvec3 a = info.reflect(m, f);
            const glm::dvec3 b = info.reflect(m, turned);
            largestChange =
                std::max(largestChange, glm::length(a - b) / std::max(glm::length(a), 1e-12));
        }
        if (info.needsTangents) {
            EXPECT_GT(largestChange, 1e-3) << info.name;
        } else {
            EXPECT_LT(largestChange, 1e-12) << info.name;
        }
    }
}

} // namespace
} // namespace shadelab::lighting
