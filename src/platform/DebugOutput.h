// SPDX-License-Identifier: MIT
#pragma once
namespace shadelab::platform {
// Installs a KHR_debug callback that prints the driver's messages to stderr, where the
// context supports it. Returns whether it did.
bool installDebugOutput();
} // namespace shadelab::platform
