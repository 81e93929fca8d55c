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

} // namespace shadelab::app
