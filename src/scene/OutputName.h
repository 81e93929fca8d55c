// SPDX-License-Identifier: MIT
#pragma once
// The default output file of a scene, made from its name. A scene's "name" is untrusted text:
// "../escaped", "/etc/x", an ESC sequence or a newline must never become part of a path. So the
// file name keeps a safe set of characters and nothing else; it is always a plain name in the
// working directory.

#include <cstddef>
#include <string>
#include <string_view>

namespace shadelab::scene {

// Longest stem made, in bytes: with an extension and a temporary name beside it, the file
// name stays well inside NAME_MAX (255).
inline constexpr std::size_t maxOutputStemBytes = 200;

// Keeps ASCII letters, digits, '-', '_' and '.', writes '_' for any other character (one per
// UTF-8 character), never starts with '.' (no hidden file, no ".."), is never empty ("scene"),
// and is at most maxOutputStemBytes long. "four-spheres" stays "four-spheres"; "../escaped"
// becomes "_._escaped".
std::string outputStem(std::string_view sceneName);

// outputStem(sceneName) + extension, e.g. ".png".
std::string defaultOutputName(std::string_view sceneName, std::string_view extension);

} // namespace shadelab::scene
