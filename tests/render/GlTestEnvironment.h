// SPDX-License-Identifier: MIT
#pragma once
// One headless context for the whole test binary, made by the first GL test, with KHR_debug
// on. A machine that cannot make one fails the GL tests: a skip would not be a pass.
// sharedRenderer() is the test's own: a fresh one for every test, dropped when it ends. A GL
// error pending after a test, or a KHR_debug error during it, fails it (GlTestEnvironment.cpp).

#include "platform/HeadlessContext.h"
#include "render/Renderer.h"
#include "scene/Scene.h"

namespace shadelab::testing {

platform::HeadlessContext& glContext();
render::Renderer& sharedRenderer();

// A built-in scene at a small size.
scene::Scene builtin(const char* name);

} // namespace shadelab::testing
