// SPDX-License-Identifier: MIT
// A model file composed into the stage's own source, as the page must (GLSL ES links one
// shader per stage; render/ModelFileInline.h), run here on the desktop's driver: it draws the
// same pixels as the file's unit of its own, with the file's PI and reflect() beside
// shadelab's, and a mistake is still at the file's own line.

#include <filesystem>
#include <memory>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "GlTestEnvironment.h"
#include "gl/Capabilities.h"
#include "lighting/ModelFile.h"
#include "lighting/Registry.h"
#include "render/ModelFileInline.h"
#include "render/Renderer.h"
#include "scene/SceneLoader.h"

namespace shadelab {
namespace {

const std::filesystem::path dir = SHADELAB_MODEL_FILE_DIR;

class ModelFileInlined : public ::testing::Test {
protected:
    void SetUp() override { testing::glContext(); }
    void TearDown() override { gl::restoreCapabilities(); }
    static void inlineUnits() {
        gl::Capabilities one = gl::capabilities();
        one.separateShaderUnits = false;
        gl::overrideCapabilities(one);
    }
    // The scene drawn with `file` in `shading`, by a new Renderer (capabilities are read when
    // a program is composed).
    static io::Image draw(const std::shared_ptr<const lighting::ModelFile>& file,
                          lighting::Shading shading) {
        scene::Scene scene = scene::loadBuiltinScene("four-spheres");
        scene.overrideModelFile(file);
        scene.overrideShading(shading);
        render::Renderer renderer;
        return render::renderOffscreen(renderer, scene, {96, 72});
    }
};

TEST_F(ModelFileInlined, TheFilesOwnNamesAreRenamedAndNothingElse) {
    const std::string shader = "const float PI = 3.14;\nstruct S { float x; };\n"
                               "float sqr(float x) { return x * x; }\n"
                               "vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y) {\n"
                               "    S s; s.x = PI; return vec3(sqr(s.x));\n}\n";
    const std::set<std::string> names = render::topLevelNames(shader);
    EXPECT_EQ(names, (std::set<std::string>{"BRDF", "PI", "S", "sqr"}));
    const std::string renamed = render::renameIdentifiers(shader, names, "p_");
    EXPECT_NE(renamed.find("p_S s; s.x = p_PI; return vec3(p_sqr(s.x));"), std::string::npos)
        << renamed;
}

// A global that is not const is the file's own name too (BRDF Explorer's g_schlick.brdf has
// `float PI = ...;`, which met the page's own PI); a function's parameters and locals are not.
TEST_F(ModelFileInlined, AGlobalThatIsNotConstIsRenamedToo) {
    const std::string shader = "float PI = 3.14;\nvec3 tint[2];\nhighp float scale, other;\n"
                               "vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y) {\n"
                               "    float local = PI; return vec3(local * scale);\n}\n";
    EXPECT_EQ(render::topLevelNames(shader),
              (std::set<std::string>{"BRDF", "PI", "scale", "tint"}));
}

TEST_F(ModelFileInlined, DrawsTheSamePixelsAsAUnitOfItsOwn) {
    // lambert.brdf defines its own PI (models.glsl has one), phong.brdf its own reflect().
    for (const char* name : {"lambert.brdf", "phong.brdf", "blinn.brdf"}) {
        const auto file = lighting::loadModelFile(dir / name, name);
        for (const lighting::Shading shading : lighting::allShadings) {
            const io::Image separate = draw(file, shading);
            inlineUnits();
            const io::Image inlined = draw(file, shading);
            gl::restoreCapabilities();
            EXPECT_EQ(separate.bytes(), inlined.bytes())
                << name << " in " << lighting::shadingName(shading);
        }
    }
}

TEST_F(ModelFileInlined, AMistakeIsAtTheFilesOwnLine) {
    const std::string text = "analytic\n::begin parameters\nfloat k 0 1 0.5\n::end parameters\n"
                             "::begin shader\nconst float PI = 3.0;\n"
                             "vec3 lighting(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y) {\n"
                             "    float a = PI * kk;\n    return vec3(a);\n}\n::end shader\n";
    const auto file =
        std::make_shared<const lighting::ModelFile>(lighting::parseModelFile(text, "t.brdf"));
    inlineUnits();
    lighting::Material material;
    lighting::useModelFile(material, file);
    render::Renderer renderer;
    std::string message = "compiled";
    try {
        renderer.programs().get(material);
    } catch (const lighting::ModelFileError& e) {
        message = e.what();
    }
    EXPECT_EQ(message.substr(0, 9), "t.brdf:8:") << message;
    EXPECT_NE(message.find("kk"), std::string::npos) << message;
    EXPECT_EQ(message.find("shadelabF_"), std::string::npos) << "the file's own names";
}

} // namespace
} // namespace shadelab
