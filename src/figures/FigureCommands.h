// SPDX-License-Identifier: MIT
#pragma once
// The figure commands: compare, sweep, plot and pitfalls.

#include <string>
#include <vector>

namespace shadelab::figures {
int compareCommand(const std::vector<std::string>& args);
int sweepCommand(const std::vector<std::string>& args);
int plotCommand(const std::vector<std::string>& args);
int pitfallsCommand(const std::vector<std::string>& args);
} // namespace shadelab::figures
