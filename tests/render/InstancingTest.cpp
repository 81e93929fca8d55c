// SPDX-License-Identifier: MIT
// Instanced draws (RendererOptions::instancing): runs of objects that share program, material,
// texture and mesh become one glDrawElementsInstanced. It must change no pixel (the matrices
// are the same floats, read from attributes instead of uniforms), in every shading mode, with
// and without a texture, and must really draw the run as one call.

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <functional>

#include <gtest/gtest.h>

#include "GlTestEnvironment.h"
#include "ReferenceCheck.h"
#include "io/PngFile.h"
#include "lighting/Registry.h"
#include "reference/ReferenceRenderer.h"
#include "render/Renderer.h"
#include "scene/SceneEdits.h"

namespace shadelab {
namespace {

struct Pair {
    io::Image separate, instanced;
    render::FrameStats separateStats, instancedStats;
};

// `make` builds the scene twice: a Scene owns its camera's observers and is not copied.
Pair renderBothWays(const std::function<scene::Scene()>& make, scene::ImageSize size) {
    testing::glContext();
    render::Renderer separate, instanced;
    instanced.setOptions({.instancing = true});
    scene::Scene a = make(), b = make();
    Pair out;
    out.separate = render::renderOffscreen(separate, a, size);
    out.separateStats = separate.lastFrameStats();
    out.instanced = render::renderOffscreen(instanced, b, size);
    out.instancedStats = instanced.lastFrameStats();
    return out;
}

// The four spheres share one mesh and one material: one instanced call draws them all.
TEST(Instancing, FourSpheresAreOneCallAndTheSamePixelsInEveryMode) {
    for (lighting::Shading shading : lighting::allShadings) {
        const Pair p = renderBothWays(
            [shading] {
                scene::Scene scene = testing::builtin("four-spheres");
                scene.overrideShading(shading);
                return scene;
            },
            {160, 90});
        EXPECT_EQ(p.separateStats.drawCalls, 4u) << lighting::shadingName(shading);
        EXPECT_EQ(p.instancedStats.drawCalls, 1u) << lighting::shadingName(shading);
        EXPECT_EQ(p.instancedStats.instanced, 4u) << lighting::shadingName(shading);
        EXPECT_EQ(p.instancedStats.triangles, p.separateStats.triangles);
        EXPECT_EQ(p.instancedStats.uniformUploads + 8u, p.separateStats.uniformUploads)
            << "two matrices an object fewer: they travel as instance attributes";
        EXPECT_EQ(p.instanced.bytes(), p.separate.bytes()) << lighting::shadingName(shading);
    }
}

// Squashed and turned spheres: the normal matrix is not mat3(model) here, and each instance
// must bring its own.
// The instanced picture is also held to the CPU reference itself.
TEST(Instancing, EachInstanceHasItsOwnNormalMatrix) {
    const auto squashed = [] {
        scene::Scene scene = testing::builtin("four-spheres");
        float degrees = 0.0f;
        for (scene::Object& o : scene.objects) {
            o.transform.then<scene::Rotate>(glm::vec3(0, 0, 1), degrees += 35.0f);
            o.transform.then<scene::Scale>(glm::vec3(1.7f, 0.5f, 1.0f));
        }
        return scene;
    };
    const scene::ImageSize size{160, 90};
    const Pair p = renderBothWays(squashed, size);
    EXPECT_EQ(p.instancedStats.drawCalls, 1u);
    EXPECT_EQ(p.instanced.bytes(), p.separate.bytes());

    const reference::Comparison c =
        reference::compareInterior(p.instanced, reference::renderReference(squashed(), size), 2);
    EXPECT_GT(c.interiorPixels, 500u) << "too few interior pixels to judge";
    EXPECT_GE(c.fractionWithin(), testing::minFractionWithin2) << c.summary();
    EXPECT_LE(c.maxDifference, testing::maxAllowedDifference) << c.summary();
    if (const char* dir = std::getenv("SHADELAB_TEST_IMAGES"); dir != nullptr && *dir != '\0') {
        io::writePng(std::filesystem::path(dir) / "instanced-squashed-spheres.png", p.instanced);
    }
}

// The same with the Earth's texture on every sphere; a different uv scale on one of them
// keeps it out of the others' call.
TEST(Instancing, TexturedRunsSplitWhereTheUvScaleDiffers) {
    const scene::Scene textures = testing::builtin("textures");
    const auto earth = std::find_if(textures.objects.begin(), textures.objects.end(),
                                    [](const scene::Object& o) { return o.name == "earth"; });
    ASSERT_NE(earth, textures.objects.end());
    for (lighting::Shading shading : lighting::allShadings) {
        const auto texturedSpheres = [&](bool oneScaled) {
            scene::Scene scene = testing::builtin("four-spheres");
            // Every sphere names one material: giving it the texture textures all four.
            scene.materials.edit(scene.objects[0].material).texture =
                textures.surfaceOf(*earth).texture;
            if (oneScaled) {
                scene::ownSurface(scene, 1).texture.uvScale = glm::vec2(2.0f, 1.0f);
            }
            scene.overrideShading(shading);
            return scene;
        };
        const Pair same = renderBothWays([&] { return texturedSpheres(false); }, {160, 90});
        EXPECT_EQ(same.instancedStats.drawCalls, 1u) << lighting::shadingName(shading);
        EXPECT_EQ(same.instanced.bytes(), same.separate.bytes()) << lighting::shadingName(shading);

        const Pair split = renderBothWays([&] { return texturedSpheres(true); }, {160, 90});
        EXPECT_GE(split.instancedStats.drawCalls, 2u) << lighting::shadingName(shading);
        EXPECT_LT(split.instancedStats.instanced, 4u) << lighting::shadingName(shading);
        EXPECT_EQ(split.instanced.bytes(), split.separate.bytes())
            << lighting::shadingName(shading);
    }
}

// Scenes with runs and singles mixed (every model three times), and one with none at all.
TEST(Instancing, BuiltInScenesKeepEveryPixel) {
    for (const char* name : {"showcase", "forest", "solar-system"}) {
        const Pair p = renderBothWays([name] { return testing::builtin(name); }, {160, 90});
        EXPECT_LE(p.instancedStats.drawCalls, p.separateStats.drawCalls) << name;
        EXPECT_EQ(p.instanced.bytes(), p.separate.bytes()) << name;
    }
}

} // namespace
} // namespace shadelab
