// SPDX-License-Identifier: MIT
#pragma once
// Scenes that load but are almost surely not what was meant: each gets one warning line on
// stderr, and the command goes on and exits 0 (the scene is valid, only suspicious).

#include <string>
#include <vector>

#include "scene/Scene.h"

namespace shadelab::cli {

// One line per suspicion, without the program name: what the loader read past in the scene's
// files (Scene::meshWarnings), the loader's located warnings (Scene::loadWarnings), a fovY under 5
// degrees (radians given for degrees?), and no lights while every object's model is lit (only
// ambient would show), and an environment light beside an object whose model is a file
// (one line per file: the sky's light leaves it out).
std::vector<std::string> sceneWarnings(const scene::Scene& scene);

// Prints each as "shadelab COMMAND: warning: ..." on stderr. Commands call it once they have
// succeeded, so a failing command still says exactly one line, its error.
void printWarnings(const std::vector<std::string>& warnings, const std::string& command);

} // namespace shadelab::cli
