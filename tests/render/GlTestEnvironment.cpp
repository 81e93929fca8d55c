// SPDX-License-Identifier: MIT
#include "GlTestEnvironment.h"

#include <memory>
#include <string>

#include <epoxy/gl.h>
#include <gtest/gtest.h>

#include "platform/DebugOutput.h"
#include "scene/SceneLoader.h"

namespace shadelab::testing {
namespace {

// Made by the first test that asks for it; the context outlives every test, the renderer
// only the test that made it.
std::unique_ptr<platform::HeadlessContext>& context() {
    static std::unique_ptr<platform::HeadlessContext> made;
    return made;
}
std::unique_ptr<render::Renderer>& renderer() {
    static std::unique_ptr<render::Renderer> made;
    return made;
}

std::string errorName(GLenum error) {
    switch (error) {
    case GL_INVALID_ENUM:
        return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE:
        return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION:
        return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION:
        return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY:
        return "GL_OUT_OF_MEMORY";
    default:
        return "GL error " + std::to_string(error);
    }
}

// Every GL test begins with a renderer no earlier test has used, and ends with no GL error
// pending and no KHR_debug error reported while it ran: a wrong call fails the test that made
// it, in every build type, not a later one that happens to look.
class GlErrorsFailTests : public ::testing::EmptyTestEventListener {
    void OnTestStart(const ::testing::TestInfo&) override {
        renderer().reset();
        errorsBefore_ = platform::debugErrorCount();
        if (context()) {
            while (glGetError() != GL_NO_ERROR) {
            }
        }
    }
    void OnTestEnd(const ::testing::TestInfo& test) override {
        renderer().reset(); // its GL objects go while the context is still current
        if (!context()) {
            return;
        }
        std::string errors;
        for (GLenum e = glGetError(); e != GL_NO_ERROR; e = glGetError()) {
            errors += (errors.empty() ? "" : ", ") + errorName(e);
        }
        const std::size_t reported = platform::debugErrorCount() - errorsBefore_;
        if (!errors.empty() || reported > 0) {
            ADD_FAILURE() << test.test_suite_name() << "." << test.name() << " left "
                          << (errors.empty() ? "no error pending" : errors) << " and " << reported
                          << " KHR_debug error(s) (printed above as 'GL debug')";
        }
    }
    std::size_t errorsBefore_ = 0;
};

// Registered before main() runs the tests (gtest_main), once per binary.
const bool registered = [] {
    ::testing::UnitTest::GetInstance()->listeners().Append(new GlErrorsFailTests);
    return true;
}();

} // namespace

platform::HeadlessContext& glContext() {
    if (!context()) {
        // KHR_debug on in every build type, so its errors reach the listener above.
        context() = std::make_unique<platform::HeadlessContext>(
            platform::HeadlessContext::Options{.debug = true});
    }
    return *context();
}

render::Renderer& sharedRenderer() {
    glContext();
    if (!renderer()) {
        renderer() = std::make_unique<render::Renderer>();
    }
    return *renderer();
}

scene::Scene builtin(const char* name) {
    return scene::loadBuiltinScene(name);
}

} // namespace shadelab::testing
