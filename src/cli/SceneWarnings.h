#pragma once
// Scenes that load but are almost surely not what was meant: each gets one warning line on
// stderr, and the command goes on and exits 0 (the scene is valid, only suspicious).

#include <string>
#include <vector>

#include "scene/Scene.h"

namespace shadelab::cli {

// One line per suspicion, without the program name: a fovY under 5 degrees (radians given
// for degrees?), and no lights while every object's model is lit (only ambient would show).
std::vector<std::string> sceneWarnings(const scene::Scene& scene);

// Prints each of sceneWarnings() as "shadelab COMMAND: warning: ..." on stderr.
void warnAboutScene(const scene::Scene& scene, const std::string& command);

} // namespace shadelab::cli
