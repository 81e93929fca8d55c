// SPDX-License-Identifier: MIT
// A model file's GLSL mistakes, compiled on this machine's driver (Mesa here), are one line
// "FILE:LINE:COL: message" at the file's own line and column (docs/model-files.md, "Errors").

#include <string>

#include <gtest/gtest.h>

#include "GlTestEnvironment.h"
#include "lighting/ModelFile.h"

namespace shadelab {
namespace {

// The message of compiling `shader` as the shader section of t.brdf (which starts on line 5),
// with parameter k, in `shading`; "compiled" when it compiles.
std::string compileError(const std::string& shader, lighting::Shading shading) {
    const std::string text = "analytic\n::begin parameters\nfloat k 0 1 0.5\n::end parameters\n"
                             "::begin shader\n" +
                             shader + "::end shader\n";
    auto file =
        std::make_shared<const lighting::ModelFile>(lighting::parseModelFile(text, "t.brdf"));
    lighting::Material material;
    material.shading = shading;
    lighting::useModelFile(material, file);
    try {
        testing::sharedRenderer().programs().get(material);
    } catch (const lighting::ModelFileError& e) {
        return e.what();
    }
    return "compiled";
}

const std::string entry = "vec3 lighting(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y) {\n";

class ModelFileGlslErrors : public ::testing::TestWithParam<lighting::Shading> {};

TEST_P(ModelFileGlslErrors, AnUndeclaredNameIsAtItsLine) {
    const std::string e = compileError(entry + "    float a = dot(N, L);\n"
                                               "    return vec3(a * kk);\n}\n",
                                       GetParam());
    // The line is the file's; the column is the one Mesa gives (it counts its own way).
    EXPECT_EQ(e.substr(0, e.find(": ", 9) + 2), "t.brdf:8:18: ") << e;
    EXPECT_NE(e.find("kk"), std::string::npos) << e;
}

TEST_P(ModelFileGlslErrors, AWrongTypeIsAtItsLine) {
    const std::string e = compileError(
        "// a comment line\n" + entry + "    float a = L;\n    return vec3(a);\n}\n", GetParam());
    EXPECT_EQ(e.substr(0, 11), "t.brdf:8:2:") << e;
}

TEST_P(ModelFileGlslErrors, AMissingSemicolonIsAtTheNextToken) {
    const std::string e =
        compileError(entry + "    float a = k\n    return vec3(a);\n}\n", GetParam());
    EXPECT_EQ(e.substr(0, 9), "t.brdf:8:") << e;
}

TEST_P(ModelFileGlslErrors, ACallOfAnUndefinedFunctionIsAtItsLine) {
    const std::string e =
        compileError("\n\n" + entry + "    return vec3(sqr(k));\n}\n", GetParam());
    EXPECT_EQ(e.substr(0, 10), "t.brdf:9:1") << e;
}

TEST_P(ModelFileGlslErrors, ImplicitIntToFloatAndAnOwnReflectCompile) {
    EXPECT_EQ(compileError("vec3 reflect(vec3 I, vec3 N) { return I - 2 * dot(N, I) * N; }\n" +
                               entry + "    return vec3(max(0, dot(N, reflect(-L, N))) * k);\n}\n",
                           GetParam()),
              "compiled");
}

TEST_P(ModelFileGlslErrors, ANameOfShadelabsOwnIsRefusedAtItsDefinition) {
    EXPECT_EQ(compileError("float spotFactor(int i, vec3 L) { return 1.0; }\n" + entry +
                               "    return vec3(k);\n}\n",
                           GetParam()),
              "t.brdf:6:7: the function name 'spotFactor' is one of shadelab's own GLSL names; "
              "rename it");
}

INSTANTIATE_TEST_SUITE_P(Modes, ModelFileGlslErrors,
                         ::testing::Values(lighting::Shading::Flat, lighting::Shading::Gouraud,
                                           lighting::Shading::Phong));

} // namespace
} // namespace shadelab
