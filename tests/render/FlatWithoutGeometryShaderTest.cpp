// The browser's flat shading (no geometry stage: faced meshes, render/FacedMesh.h) on the
// desktop, against the CPU reference with the bounds of ReferenceCheck.h, for every model, with
// a texture and with instancing. So `make test` proves the web path without a browser.

#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "GlTestEnvironment.h"
#include "ReferenceCheck.h"
#include "gl/Capabilities.h"
#include "lighting/Registry.h"
#include "reference/ReferenceRenderer.h"
#include "render/ShaderComposer.h"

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

TEST_F(WithoutGeometryShader, TexturedAndInstancedMatchTheReference) {
    scene::Scene textured = testing::builtin("textures");
    textured.overrideShading(lighting::Shading::Flat);
    expectMatch(textured, "flat textures");
    scene::Scene eight = testing::builtin("eight-lights");
    eight.overrideShading(lighting::Shading::Flat);
    render::RendererOptions instanced;
    instanced.instancing = true;
    expectMatch(eight, "flat eight-lights instanced", instanced);
}

} // namespace
} // namespace shadelab
