// SPDX-License-Identifier: MIT
#include "GlTestEnvironment.h"

#include <memory>

#include "scene/SceneLoader.h"

namespace shadelab::testing {

platform::HeadlessContext& glContext() {
    static platform::HeadlessContext context;
    return context;
}

render::Renderer& sharedRenderer() {
    glContext();
    static render::Renderer renderer;
    return renderer;
}

scene::Scene builtin(const char* name) {
    return scene::loadBuiltinScene(name);
}

} // namespace shadelab::testing
