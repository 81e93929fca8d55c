// SPDX-License-Identifier: MIT
// A new material parameter is one row: built with SHADELAB_TEST_PARAMETER, Material has one
// more field (testGloss) and lighting/Parameters.cpp one more row, and no other file knows of
// it. Yet the loader reads and checks it, the writer saves it, `shadelab models` lists it, the
// figure options take it, and the MaterialBlock uploads it where the GLSL reads it.

#include <cstring>
#include <fstream>
#include <string>

#include <epoxy/gl.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli/ModelsListing.h"
#include "figures/MaterialOptions.h"
#include "lighting/Parameters.h"
#include "lighting/Registry.h"
#include "platform/HeadlessContext.h"
#include "render/MaterialBlock.h"
#include "scene/SceneEdits.h"
#include "scene/SceneLoader.h"
#include "scene/SceneWriter.h"

namespace shadelab {
namespace {

std::string sceneWith(const std::string& material) {
    return R"({"format": 1, "camera": {"eye": [0, 0, 4], "target": [0, 0, 0]},
               "lights": [{"type": "point", "position": [2, 2, 2]}],
               "objects": [{"mesh": "sphere", "material": )" +
           material + "}]}";
}

TEST(ParameterRow, TheLoaderReadsTheNewRow) {
    const scene::Scene scene =
        scene::parseScene(sceneWith(R"({"model": "phong", "testGloss": 0.75})"), "row.json", ".");
    EXPECT_FLOAT_EQ(scene.materialOf(0).testGloss, 0.75f);
    const scene::Scene defaults = scene::parseScene(sceneWith("{}"), "row.json", ".");
    EXPECT_FLOAT_EQ(defaults.materialOf(0).testGloss, 0.25f);
}

TEST(ParameterRow, TheLoaderChecksTheNewRowsRange) {
    try {
        scene::parseScene(sceneWith(R"({"testGloss": 1.5})"), "row.json", ".");
        FAIL() << "testGloss 1.5 is outside [0, 1]";
    } catch (const scene::SceneError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("row.json:"), std::string::npos) << message;
        EXPECT_NE(message.find("testGloss"), std::string::npos) << message;
    }
}

TEST(ParameterRow, TheWriterSavesItAndItReadsBack) {
    // The writer starts from the scene's source text, so the scene comes from a file.
    const std::string path = ::testing::TempDir() + "parameter-row.json";
    std::ofstream(path) << sceneWith(R"({"testGloss": 0.5})");
    scene::Scene scene = scene::loadSceneFile(path);
    scene::ownSurface(scene, 0).params.testGloss = 0.625f;
    const std::string saved = scene::sceneToJson(scene);
    const auto json = nlohmann::json::parse(saved);
    EXPECT_DOUBLE_EQ(json["objects"][0]["material"]["testGloss"].get<double>(), 0.625);
    const scene::Scene again = scene::parseScene(saved, "saved.json", ".");
    EXPECT_FLOAT_EQ(again.materialOf(0).testGloss, 0.625f);
}

TEST(ParameterRow, ModelsListsIt) {
    const std::string listing = cli::modelsListing();
    EXPECT_NE(listing.find("testGloss"), std::string::npos) << listing;
    EXPECT_NE(listing.find("a parameter that exists only to test the table"), std::string::npos);
}

TEST(ParameterRow, TheFigureOptionsTakeIt) {
    lighting::Material m;
    figures::parseParameterEdit("testGloss", "0.9", "--testGloss")(m);
    EXPECT_FLOAT_EQ(m.testGloss, 0.9f);
    EXPECT_THROW(figures::parseParameterEdit("testGloss", "2", "--testGloss"), cli::UsageError);
}

TEST(ParameterRow, PresetsLeaveARowNoModelReadsAlone) {
    lighting::Material m;
    m.testGloss = 0.8f;
    EXPECT_FLOAT_EQ(lighting::withPreset(m).testGloss, 0.8f);
}

TEST(ParameterRow, TheMaterialBlockUploadsItWhereTheGlslReadsIt) {
    const auto rows = lighting::parameters();
    std::size_t row = 0;
    while (row < rows.size() && rows[row].key != "testGloss") {
        ++row;
    }
    ASSERT_LT(row, rows.size());
    lighting::Material m;
    m.testGloss = 0.375f;
    const std::vector<std::byte> block = render::packMaterial(m);
    float packed = 0.0f;
    std::memcpy(&packed, block.data() + render::materialBlockLayout().offsets[row], sizeof packed);
    EXPECT_FLOAT_EQ(packed, 0.375f);
    const std::string glsl = render::materialBlockGlsl();
    EXPECT_NE(glsl.find("float testGloss;"), std::string::npos) << glsl;

    // The driver's own layout of the generated block puts it at the packer's offset.
    platform::HeadlessContext context;
    const std::string source = "#version 330 core\n" + glsl +
                               "out vec4 colour;\n"
                               "void main() { colour = vec4(uMaterial.testGloss); }\n";
    const GLuint shader = glCreateShader(GL_FRAGMENT_SHADER);
    const char* text = source.c_str();
    glShaderSource(shader, 1, &text, nullptr);
    glCompileShader(shader);
    GLint ok = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    ASSERT_EQ(ok, GL_TRUE) << source;
    const GLuint program = glCreateProgram();
    glAttachShader(program, shader);
    glLinkProgram(program);
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    ASSERT_EQ(ok, GL_TRUE);
    const char* name = "uMaterial.testGloss";
    GLuint index = GL_INVALID_INDEX;
    glGetUniformIndices(program, 1, &name, &index);
    ASSERT_NE(index, GL_INVALID_INDEX);
    GLint offset = -1;
    glGetActiveUniformsiv(program, 1, &index, GL_UNIFORM_OFFSET, &offset);
    EXPECT_EQ(static_cast<std::size_t>(offset), render::materialBlockLayout().offsets[row]);
    GLint size = 0;
    glGetActiveUniformBlockiv(program, glGetUniformBlockIndex(program, "MaterialBlock"),
                              GL_UNIFORM_BLOCK_DATA_SIZE, &size);
    EXPECT_EQ(static_cast<std::size_t>(size), render::materialBlockLayout().sizeInBytes);
    glDeleteProgram(program);
    glDeleteShader(shader);
}

} // namespace
} // namespace shadelab
