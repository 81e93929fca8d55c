// SPDX-License-Identifier: MIT
#pragma once
// Each subcommand is one function in its own file. main.cpp's table lists them for --help.

#include <string>
#include <vector>

namespace shadelab::app {

using Args = std::vector<std::string>;

int renderCommand(const Args& args);
int animateCommand(const Args& args);
int scenesCommand(const Args& args);
int modelsCommand(const Args& args);
int benchCommand(const Args& args);
int pickCommand(const Args& args);
// `shadelab --version` (VersionCommand.cpp) and `shadelab completion bash` (Completion.cpp),
// which main.cpp runs before the command table.
int versionCommand(const Args& args);
int completionCommand(const Args& args, const std::vector<std::string>& commands);

} // namespace shadelab::app
