// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
namespace shadelab::platform {
// Installs a KHR_debug callback that prints the driver's messages to stderr, where the
// context supports it. Returns whether it did.
bool installDebugOutput();
// How many API errors (messages of type error, not from the shader compiler, whose errors
// gl::Shader reports) the callback has had since the process began: the GL tests fail a test
// during which it grew (tests/render/GlTestEnvironment.cpp).
std::size_t debugErrorCount();
} // namespace shadelab::platform
