// SPDX-License-Identifier: MIT
// The paths the browser takes (gl/Capabilities.h), run on the desktop: flat shading without a
// geometry stage (faced meshes, render/FacedMesh.h) against the CPU reference with the bounds
// of ReferenceCheck.h, for every model, with a texture, with instancing and with shadows; and
// picking without depth readback against picking with it. So `make test` proves the web paths
// without a browser.

#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "GlTestEnvironment.h"
#include "ReferenceCheck.h"
#include "ShadowScenes.h"
#include "TestAssets.h"
#include "gl/Capabilities.h"
#include "lighting/Registry.h"
#include "reference/ReferenceRenderer.h"
#include "render/PickPass.h"
#include "render/ShaderComposer.h"
#include "scene/SceneLoader.h"

namespace shadelab {
namespace {

// WebGL2's capabilities for the length of one test, and a Renderer that never saw others.
class WithoutGeometryShader : public ::testing::Test {
protected:
    void SetUp() override {
        testing::glContext();
        gl::Capabilities web = gl::capabilities();
        web.geometryShaders = false;
        gl::overrideCapabilities(web);
    }
    void TearDown() override { gl::restoreCapabilities(); }

    void expectMatch(scene::Scene& scene, const std::string& label,
                     const render::RendererOptions& options = {}) {
        render::Renderer renderer;
        renderer.setOptions(options);
        const scene::ImageSize size = testing::referenceTestSize;
        const io::Image gpu = render::renderOffscreen(renderer, scene, size);
        const reference::ReferenceImage cpu = reference::renderReference(scene, size);
        const reference::Comparison c = reference::compareInterior(gpu, cpu, 2);
        std::printf("[ faced     ] %-32s %s\n", label.c_str(), c.summary().c_str());
        EXPECT_GT(c.interiorPixels, 500u) << label;
        EXPECT_GE(c.fractionWithin(), testing::minFractionWithin2) << label << ": " << c.summary();
        EXPECT_LE(c.maxDifference, testing::maxAllowedDifference) << label << ": " << c.summary();
    }
};

TEST_F(WithoutGeometryShader, FlatHasOnlyTwoStages) {
    EXPECT_EQ(render::stagesFor(lighting::Shading::Flat).size(), 2u);
}

TEST_F(WithoutGeometryShader, EveryModelMatchesTheReference) {
    for (std::size_t i = 0; i < lighting::models().size(); ++i) {
        const auto model = static_cast<lighting::ModelId>(i);
        scene::Scene scene = testing::builtin("four-spheres");
        scene.overrideModel(model);
        scene.overrideShading(lighting::Shading::Flat);
        expectMatch(scene, "flat " + std::string(lighting::model(model).name));
    }
}

// The textures scene minifies its texels, where the reference's sampling is not the GPU's
// (TextureMatchTest.cpp), so here the faced path is held to the geometry stage's picture, on
// the reference's interior pixels, with the same bounds.
TEST_F(WithoutGeometryShader, TexturedEqualsTheGeometryStage) {
    scene::Scene textured = testing::builtin("textures");
    textured.overrideShading(lighting::Shading::Flat);
    const scene::ImageSize size = testing::referenceTestSize;
    render::Renderer faced;
    const io::Image web = render::renderOffscreen(faced, textured, size);
    gl::restoreCapabilities();
    render::Renderer geometryStage;
    reference::ReferenceImage desktop = reference::renderReference(textured, size);
    desktop.image = render::renderOffscreen(geometryStage, textured, size);
    const reference::Comparison c = reference::compareInterior(web, desktop, 2);
    std::printf("[ faced     ] %-32s %s\n", "flat textures vs flat.geom", c.summary().c_str());
    EXPECT_GT(c.interiorPixels, 500u);
    EXPECT_GE(c.fractionWithin(), testing::minFractionWithin2) << c.summary();
    EXPECT_LE(c.maxDifference, testing::maxAllowedDifference) << c.summary();
}

TEST_F(WithoutGeometryShader, InstancedMatchesTheReference) {
    scene::Scene eight = testing::builtin("eight-lights");
    eight.overrideShading(lighting::Shading::Flat);
    render::RendererOptions instanced;
    instanced.instancing = true;
    expectMatch(eight, "flat eight-lights instanced", instanced);
}

// Flat shading's face parts (shaders/shadows.glsl) from the vertex stage: shadows of a sun,
// of a point light among spheres of which one casts none, and on a textured ground, against
// the reference's shadow rays (ShadowMatchTest.cpp's scenes and bounds).
TEST_F(WithoutGeometryShader, FlatWithShadowsMatchesTheReference) {
    testing::writeAsset("shadow-quadrants.png", testing::quadrants(8));
    const auto flat = [](const char* model) {
        return std::string(R"({"model": ")") + model + R"(", "shading": "flat", "rd": 0.7})";
    };
    const auto parsed = [](const std::string& text) {
        return scene::parseScene(text, "shadow.json", testing::assetDirectory());
    };
    for (const char* model : {"lambert", "phong", "cook-torrance"}) {
        scene::Scene sun = parsed(testing::sunOverPlane(flat(model)));
        expectMatch(sun, std::string("flat shadows sun ") + model);
    }
    scene::Scene point = parsed(testing::pointAmongFourSpheres(flat("blinn")));
    expectMatch(point, "flat shadows point blinn");
    scene::Scene ground = parsed(testing::texturedGround(flat("lambert"), "shadow-quadrants.png"));
    expectMatch(ground, "flat shadows textured ground");
}

// The depth's bits through a second id pass give the same world point as the depth buffer.
TEST(WithoutDepthReadback, PickGivesTheSamePoints) {
    testing::glContext();
    scene::Scene scene = testing::builtin("four-spheres");
    const scene::ImageSize size = testing::referenceTestSize;
    render::PickPass withDepth;
    withDepth.draw(scene, scene::frameOf(scene, size.aspectRatio(), 0.0), size);
    gl::Capabilities web = gl::capabilities();
    web.depthReadback = false;
    gl::overrideCapabilities(web);
    render::PickPass withoutDepth;
    withoutDepth.draw(scene, scene::frameOf(scene, size.aspectRatio(), 0.0), size);
    gl::restoreCapabilities();
    int hits = 0;
    for (int y = 0; y < size.height; y += 7) {
        for (int x = 0; x < size.width; x += 7) {
            const auto a = withDepth.at(x, y);
            const auto b = withoutDepth.at(x, y);
            ASSERT_EQ(a.has_value(), b.has_value()) << x << "," << y;
            if (a) {
                ++hits;
                EXPECT_EQ(a->index, b->index) << x << "," << y;
                EXPECT_EQ(a->position, b->position) << x << "," << y;
            }
        }
    }
    EXPECT_GT(hits, 20);
}

} // namespace
} // namespace shadelab
