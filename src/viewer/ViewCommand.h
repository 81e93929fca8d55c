// SPDX-License-Identifier: MIT
#pragma once
// shadelab view [SCENE] [...]: the interactive viewer.

#include <string>
#include <vector>

namespace shadelab::viewer {
int viewCommand(const std::vector<std::string>& args);
} // namespace shadelab::viewer
