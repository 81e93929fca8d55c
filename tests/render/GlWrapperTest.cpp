// SPDX-License-Identifier: MIT
// The gl/ wrappers: move-only RAII, and loud, precise failures.

#include <filesystem>
#include <fstream>
#include <type_traits>

#include <gtest/gtest.h>

#include "GlTestEnvironment.h"
#include "gl/Buffer.h"
#include "gl/Framebuffer.h"
#include "gl/Program.h"
#include "gl/Shader.h"
#include "gl/VertexArray.h"
#include "lighting/Registry.h"
#include "render/LightingProgram.h"

namespace shadelab {
namespace {

template <typename T>
constexpr bool isMoveOnly =
    !std::is_copy_constructible_v<T> && !std::is_copy_assignable_v<T> &&
    std::is_nothrow_move_constructible_v<T> && std::is_nothrow_move_assignable_v<T>;

static_assert(isMoveOnly<gl::Buffer>);
static_assert(isMoveOnly<gl::VertexArray>);
static_assert(isMoveOnly<gl::Shader>);
static_assert(isMoveOnly<gl::Program>);
static_assert(isMoveOnly<gl::Framebuffer>);

TEST(GlWrappers, ContextIsCoreProfile33OrLater) {
    const platform::ContextInfo& info = testing::glContext().info();
    std::printf("[ context ] %s, GL %s via %s\n", info.renderer.c_str(), info.version.c_str(),
                info.backend.c_str());
    EXPECT_GE(info.majorVersion * 10 + info.minorVersion, 33);
}

TEST(GlWrappers, CompileErrorNamesStageFileAndLine) {
    testing::glContext();
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / "shadelab-bad-shaders";
    std::filesystem::create_directories(dir);
    for (const auto& entry : std::filesystem::directory_iterator(SHADELAB_SOURCE_SHADER_DIR)) {
        std::filesystem::copy_file(entry.path(), dir / entry.path().filename(),
                                   std::filesystem::copy_options::overwrite_existing);
    }
    {
        std::ofstream frag(dir / "surface.frag", std::ios::app);
        frag << "\nvoid broken() { undeclaredThing = 1; }\n";
    }
    auto sources = render::directoryShaderSources(dir);
    try {
        render::LightingProgram program(*sources, lighting::defaultModel(),
                                        lighting::Shading::Phong);
        FAIL() << "a broken shader compiled";
    } catch (const gl::ShaderError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("fragment"), std::string::npos) << message;
        EXPECT_NE(message.find("surface.frag:"), std::string::npos) << message;
        EXPECT_NE(message.find("undeclaredThing"), std::string::npos) << message;
        EXPECT_EQ(message.find('\n'), std::string::npos) << "one line: " << message;
    }
    std::filesystem::remove_all(dir);
}

// A uniform the code always sets but the program lacks is named in a debug build (a sanitizer
// build is one), and costs nothing in a release build.
TEST(GlWrappers, AMissingRequiredUniformIsNamedInADebugBuild) {
    testing::glContext();
    const gl::Shader vertex(GL_VERTEX_SHADER,
                            "#version 330 core\nuniform mat4 uUsed;\nvoid main() { gl_Position = "
                            "uUsed * vec4(0.0, 0.0, 0.0, 1.0); }\n",
                            {"tiny.vert"});
    const gl::Shader fragment(GL_FRAGMENT_SHADER,
                              "#version 330 core\nout vec4 c;\nvoid main() "
                              "{ c = vec4(1.0); }\n",
                              {"tiny.frag"});
    const gl::Program program({&vertex, &fragment}, "tiny");
    ::testing::internal::CaptureStderr();
    EXPECT_GE(program.requiredUniform("uUsed"), 0);
    EXPECT_EQ(program.requiredUniform("uMisspelt"), -1);
    const std::string printed = ::testing::internal::GetCapturedStderr();
#ifndef NDEBUG
    EXPECT_NE(printed.find("the program tiny has no active uniform uMisspelt"), std::string::npos)
        << printed;
    EXPECT_EQ(printed.find("uUsed"), std::string::npos) << printed;
#else
    EXPECT_EQ(printed, "");
#endif
}

TEST(GlWrappers, FramebufferOverTheLimitIsAClearError) {
    testing::glContext();
    EXPECT_THROW(gl::Framebuffer(1 << 20, 16), std::invalid_argument);
}

} // namespace
} // namespace shadelab
