// SPDX-License-Identifier: MIT
// shaders/models.glsl must define every function the registry names: the composer #defines
// REFLECT and AMBIENT to them, and a missing one only fails when a GL context compiles it.

#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "lighting/Registry.h"

namespace shadelab::lighting {
namespace {

std::string readModelsGlsl() {
    const std::string path = std::string(SHADELAB_SHADER_DIR) + "/models.glsl";
    std::ifstream in(path);
    EXPECT_TRUE(in) << "cannot open " << path;
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// A definition, not a mere mention: `vec3 name(MaterialParams m, ...) {` at the start of a line.
bool definesVec3Function(const std::string& source, std::string_view name) {
    const std::regex definition("(^|\\n)vec3[ \\t]+" + std::string(name) +
                                "[ \\t]*\\(MaterialParams[^)]*\\)[ \\t\\n]*\\{");
    return std::regex_search(source, definition);
}

TEST(ShaderSource, DefinesEveryRegistryFunction) {
    const std::string source = readModelsGlsl();
    ASSERT_FALSE(source.empty());
    for (const ModelInfo& info : models()) {
        EXPECT_TRUE(definesVec3Function(source, info.glslFunction))
            << info.name << ": " << info.glslFunction;
        EXPECT_TRUE(definesVec3Function(source, info.glslAmbient))
            << info.name << ": " << info.glslAmbient;
    }
}

// The composer includes the file into every stage after its own #version and before its
// uniforms, so the file itself must hold neither.
TEST(ShaderSource, HasNoVersionOrUniforms) {
    const std::string source = readModelsGlsl();
    EXPECT_FALSE(std::regex_search(source, std::regex("(^|\\n)[ \\t]*#[ \\t]*version")));
    EXPECT_FALSE(std::regex_search(source, std::regex("(^|\\n)[ \\t]*uniform[ \\t]")));
}

// The C++ side names the same functions: a registry entry whose GLSL name differs from the C++
// function's pattern would be a copy-and-paste slip.
TEST(ShaderSource, ReflectNamesFollowTheModelNames) {
    for (const ModelInfo& info : models()) {
        std::string expected = "reflect";
        bool upper = true;
        for (char ch : info.name) {
            if (ch == '-') {
                upper = true;
                continue;
            }
            expected += upper ? static_cast<char>(ch - 'a' + 'A') : ch;
            upper = false;
        }
        EXPECT_EQ(info.glslFunction, expected) << info.name;
    }
}

} // namespace
} // namespace shadelab::lighting
