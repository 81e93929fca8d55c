// SPDX-License-Identifier: MIT
#pragma once
// One headless context for the whole test binary, made before the first GL test runs.
// A machine that cannot make one fails the GL tests: a skip would not be a pass.

#include "platform/HeadlessContext.h"
#include "render/Renderer.h"
#include "scene/Scene.h"

namespace shadelab::testing {

platform::HeadlessContext& glContext();
render::Renderer& sharedRenderer();

// A built-in scene at a small size.
scene::Scene builtin(const char* name);

} // namespace shadelab::testing
