// SPDX-License-Identifier: MIT
// The .brdf parser (lighting/ModelFile.h): the project's own sample files parse, and each kind
// of mistake is one line naming the file's own line and column (docs/model-files.md, "Errors").

#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "lighting/ModelFile.h"

namespace shadelab::lighting {
namespace {

std::string readData(const std::string& name) {
    std::ifstream in(std::string(SHADELAB_MODEL_FILE_DIR) + "/" + name);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// The one-line message of parsing `text` as "t.brdf", or "parsed" when it parses.
std::string errorOf(const std::string& text) {
    try {
        parseModelFile(text, "t.brdf");
    } catch (const ModelFileError& e) {
        return e.what();
    }
    return "parsed";
}

const std::string shaderOk =
    "::begin shader\n"
    "vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y) { return vec3(k); }\n"
    "::end shader\n";

std::string withParameters(const std::string& lines) {
    return "analytic\n::begin parameters\n" + lines + "::end parameters\n" + shaderOk;
}

TEST(ModelFile, ReadsTheSampleLambert) {
    const ModelFile f = parseModelFile(readData("lambert.brdf"), "lambert.brdf");
    ASSERT_EQ(f.parameters.size(), 2u);
    EXPECT_EQ(f.parameters[0].name, "rd");
    EXPECT_EQ(f.parameters[0].type, ModelParameterType::Colour);
    EXPECT_FLOAT_EQ(f.parameters[0].defaultValue.y, 0.647f);
    EXPECT_EQ(f.parameters[0].line, 4);
    EXPECT_EQ(f.parameters[0].column, 7);
    EXPECT_EQ(f.form, ModelForm::Brdf);
    EXPECT_TRUE(f.hasAmbient);
    EXPECT_EQ(f.shaderFirstLine, 8);
    EXPECT_EQ(f.entry().line, 10);
    EXPECT_EQ(f.entry().column, 6);
}

TEST(ModelFile, ReadsTheLightingFormAndItsFunctions) {
    const ModelFile f = parseModelFile(readData("phong.brdf"), "phong.brdf");
    EXPECT_EQ(f.form, ModelForm::Lighting);
    ASSERT_EQ(f.functions.size(), 3u);
    EXPECT_EQ(f.functions[0].name, "reflect");
    EXPECT_EQ(f.functions[1].name, "lighting");
    const ModelParameter* h = f.find("h");
    ASSERT_NE(h, nullptr);
    EXPECT_EQ(h->min, 0.0f);
    EXPECT_EQ(h->max, 512.0f);
    EXPECT_EQ(h->defaultValue.x, 32.0f);
}

TEST(ModelFile, ReadsFloatsBoolsAndCommentsAsBrdfExplorerWritesThem) {
    const ModelFile f = parseModelFile(withParameters("# a comment\n"
                                                      "float k .5 1 .75   # trailing comment\n"
                                                      "bool guard 1\n"
                                                      "color c 1 .5 0\n"),
                                       "t.brdf");
    ASSERT_EQ(f.parameters.size(), 3u);
    EXPECT_FLOAT_EQ(f.parameters[0].min, 0.5f);
    EXPECT_FLOAT_EQ(f.parameters[0].defaultValue.x, 0.75f);
    EXPECT_EQ(f.parameters[1].type, ModelParameterType::Bool);
    EXPECT_EQ(f.parameters[1].defaultValue.x, 1.0f);
    EXPECT_FLOAT_EQ(f.parameters[2].defaultValue.y, 0.5f);
}

TEST(ModelFile, BadParameterLinesNameTheirLineAndColumn) {
    EXPECT_EQ(errorOf(withParameters("float k 0 1\n")),
              "t.brdf:3:12: too few values: write float NAME MIN MAX DEFAULT");
    EXPECT_EQ(errorOf(withParameters("float k 0 1 .5 2\n")),
              "t.brdf:3:16: unexpected '2': write float NAME MIN MAX DEFAULT (a comment starts "
              "with #)");
    EXPECT_EQ(errorOf(withParameters("int k 0 1 1\n")),
              "t.brdf:3:1: unknown parameter type 'int'; write float, bool or color");
    EXPECT_EQ(errorOf(withParameters("float k 0 one 1\n")), "t.brdf:3:11: 'one' is not a number");
    EXPECT_EQ(errorOf(withParameters("  bool k 2\n")),
              "t.brdf:3:10: a bool's default is 0 or 1, not 2");
    EXPECT_EQ(errorOf(withParameters("float k 0 1 .5\nfloat k 0 1 .5\n")),
              "t.brdf:4:7: the parameter 'k' is declared twice (first on line 3); remove one");
    EXPECT_EQ(errorOf(withParameters("float k 2 1 1.5\n")),
              "t.brdf:3:9: the minimum 2 is above the maximum 1; swap them");
}

TEST(ModelFile, ADefaultOutOfItsRangeIsNamed) {
    EXPECT_EQ(errorOf(withParameters("float k 1 512 600\n")),
              "t.brdf:3:15: the default 600 is outside [1, 512]; choose a default in the range");
    EXPECT_EQ(errorOf(withParameters("color k 1 1.5 0\n")),
              "t.brdf:3:11: the default 1.5 is outside [0, 1]; choose a default in the range");
}

TEST(ModelFile, NamesThatClashAreRefused) {
    EXPECT_EQ(errorOf(withParameters("float float 0 1 1\n")),
              "t.brdf:3:7: the parameter name 'float' is a GLSL keyword; choose another name");
    EXPECT_EQ(errorOf(withParameters("float dot 0 1 1\n")),
              "t.brdf:3:7: the parameter name 'dot' is a GLSL built-in; choose another name");
    EXPECT_EQ(errorOf(withParameters("float gl_Position 0 1 1\n")),
              "t.brdf:3:7: the parameter name 'gl_Position' is a GLSL built-in; choose another "
              "name");
    EXPECT_EQ(errorOf(withParameters("float shadelabExposure 0 1 1\n")),
              "t.brdf:3:7: the parameter name 'shadelabExposure' starts with shadelab, which "
              "shadelab reserves for its own GLSL names; choose another name");
    EXPECT_EQ(errorOf(withParameters("float 2k 0 1 1\n")),
              "t.brdf:3:7: the parameter name '2k' is not a GLSL identifier (letters, digits and "
              "_, not starting with a digit); choose another name");
    // BRDF Explorer's own names are the file's: m, n, k, c, R and PI are fine.
    EXPECT_EQ(errorOf(withParameters("float m 0 1 1\nfloat R 0 1 1\nfloat PI 0 4 3\n")), "parsed");
}

TEST(ModelFile, NeitherOrBothFunctionsAreRefused) {
    EXPECT_EQ(errorOf("analytic\n::begin shader\nfloat f(float x) { return x; }\n::end shader\n"),
              "t.brdf:2:1: the shader defines neither BRDF() nor lighting(); define vec3 "
              "BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y) or vec3 lighting(vec3 L, vec3 V, vec3 "
              "N, vec3 X, vec3 Y)");
    EXPECT_EQ(errorOf("analytic\n::begin shader\n"
                      "vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y) { return V; }\n"
                      "// a comment: lighting( is not a definition\n"
                      "  vec3 lighting(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y) { return V; }\n"
                      "::end shader\n"),
              "t.brdf:5:8: the shader defines both BRDF() and lighting(); keep one: BRDF() "
              "returns f, lighting() returns c(L) = pi f (N.L)+");
    EXPECT_EQ(errorOf("analytic\n::begin shader\n"
                      "vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y) { return V; }\n"
                      "vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y) { return V; }\n"
                      "::end shader\n"),
              "t.brdf:4:6: BRDF() is defined twice (first on line 3); keep one");
    EXPECT_EQ(errorOf("analytic\n::begin shader\n"
                      "vec3 lighting(vec3 L, vec3 V, vec3 N) { return V; }\n::end shader\n"),
              "t.brdf:3:6: lighting() is called as vec3 lighting(vec3 L, vec3 V, vec3 N, vec3 X, "
              "vec3 Y); define it so");
}

TEST(ModelFile, MissingSectionsAndStrayTextAreRefused) {
    EXPECT_EQ(errorOf(""), "t.brdf:1:1: the file is empty; a model file starts with the line "
                           "'analytic'");
    EXPECT_EQ(errorOf("# only a comment\nmeasured\n"),
              "t.brdf:2:1: a model file starts with the line 'analytic' (BRDF Explorer's "
              "analytic format); add it as the first line");
    EXPECT_EQ(errorOf("analytic\n::begin parameters\nfloat k 0 1 1\n::end parameters\n"),
              "t.brdf:4:1: no shader section; add ::begin shader, the GLSL that defines BRDF() "
              "or lighting(), and ::end shader");
    EXPECT_EQ(errorOf("analytic\n::begin parameters\nfloat k 0 1 1\n" + shaderOk),
              "t.brdf:4:1: ::begin inside the parameters section; close it first with ::end "
              "parameters");
    EXPECT_EQ(errorOf("analytic\n::begin shader\nvec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 "
                      "Y) { return V; }\n"),
              "t.brdf:2:1: the shader section is never closed; add ::end shader");
    EXPECT_EQ(errorOf("analytic\nfloat k 0 1 1\n" + shaderOk),
              "t.brdf:2:1: text outside a section; put parameters between ::begin parameters "
              "and ::end parameters, GLSL between ::begin shader and ::end shader, or start the "
              "line with #");
    EXPECT_EQ(errorOf("analytic\n" + shaderOk + shaderOk),
              "t.brdf:5:9: a second shader section; a file has one of each");
}

TEST(ModelFile, ValuesLiveOnTheMaterialAndRdTakesTheTexturesRule) {
    auto file =
        std::make_shared<const ModelFile>(parseModelFile(readData("phong.brdf"), "phong.brdf"));
    Material m;
    useModelFile(m, file);
    ASSERT_EQ(m.fileValues.size(), 4u);
    EXPECT_EQ(m.rd, glm::vec3(0.385f, 0.647f, 0.812f));
    setModelFileValue(m, *file->indexOf("rd"), glm::vec3(0.8f, 0.2f, 0.2f));
    EXPECT_EQ(m.rd, glm::vec3(0.8f, 0.2f, 0.2f));
    setModelFileValue(m, *file->indexOf("h"), glm::vec3(40.0f));
    EXPECT_EQ(modelFileValue(m, *file->indexOf("h")).x, 40.0f);
    EXPECT_EQ(m.h, Material{}.h); // the built-in's field is not the file's
    EXPECT_EQ(modelValueProblem(*file->find("h"), glm::vec3(600.0f)), "a number in [0, 512]");
    EXPECT_EQ(modelValueProblem(*file->find("h"), glm::vec3(6.0f)), "");
    useModelFile(m, nullptr);
    EXPECT_TRUE(m.fileValues.empty());
}

} // namespace
} // namespace shadelab::lighting
