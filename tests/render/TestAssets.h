// SPDX-License-Identifier: MIT
#pragma once
// Small images the GL tests write for themselves, in one temporary folder per test binary.

#include <filesystem>
#include <string>

#include "io/Image.h"

namespace shadelab::testing {

// A fresh folder, removed when the test binary exits.
const std::filesystem::path& assetDirectory();

// Writes `image` as NAME (a PNG) into assetDirectory() and returns its path.
std::filesystem::path writeAsset(const std::string& name, const io::Image& image);

// An image of four quadrants, red top-left, green top-right, blue bottom-left, white
// bottom-right (as seen in the file), each `side` / 2 pixels square: any flip or mirror of a
// mapping moves a colour to another corner.
io::Image quadrants(int side);

} // namespace shadelab::testing
