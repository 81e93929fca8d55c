// SPDX-License-Identifier: MIT
#pragma once
// The images of the built-in scenes (scenes/textures/), made by code rather than taken from
// any asset pack: tileable value noise, rings, bricks, planets and a sky. Deterministic, so
// `make textures` reproduces the committed files byte for byte and a test can check that.

#include <functional>
#include <string>
#include <vector>

#include "io/Image.h"

namespace shadelab::tools {

struct GeneratedTexture {
    std::string fileName; // relative to scenes/, e.g. "textures/ground.png"
    std::function<io::Image()> make;
};

const std::vector<GeneratedTexture>& generatedTextures();

} // namespace shadelab::tools
