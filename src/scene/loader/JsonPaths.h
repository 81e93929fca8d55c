// SPDX-License-Identifier: MIT
#pragma once
// The JSON path syntax that names a value in messages and in the position map, e.g.
// "objects[2].material.h". Every message spells a path through these functions. Paths are for
// people only: positions are kept in a tree (Positions), not under path text.

#include <cstddef>
#include <string>
#include <string_view>

namespace shadelab::scene::loader {

// `parent.key`, or `parent["key"]` when the key is not a plain identifier.
std::string memberPath(const std::string& parent, std::string_view key);

// `parent[index]`.
std::string elementPath(const std::string& parent, std::size_t index);

// The path as a message shows it: the root has the empty path, shown as "(top level)".
std::string displayPath(const std::string& path);

} // namespace shadelab::scene::loader
