// SPDX-License-Identifier: MIT
// The JSON path syntax of messages and of the position map (see JsonPaths.h).

#include "scene/loader/JsonPaths.h"

#include <algorithm>

#include <nlohmann/json.hpp>

#include "scene/Text.h"

namespace shadelab::scene::loader {
namespace {

// Keys that read unambiguously after a dot; any other key is written as a quoted JSON string.
bool isPlainKey(std::string_view key) {
    if (key.empty()) {
        return false;
    }
    return std::all_of(key.begin(), key.end(), [](unsigned char c) {
        return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
               c == '_' || c == '-';
    });
}

} // namespace

std::string memberPath(const std::string& parent, std::string_view key) {
    // A path names a place for a reader, so a long key is cut ("…"); positions are found
    // through Positions, never by matching path text.
    const std::string shown = truncateUtf8(key, quotedWordBytes);
    if (isPlainKey(key)) {
        return parent.empty() ? shown : parent + "." + shown;
    }
    using nlohmann::json;
    return parent + "[" + json(shown).dump(-1, ' ', false, json::error_handler_t::replace) + "]";
}

std::string elementPath(const std::string& parent, std::size_t index) {
    return parent + "[" + std::to_string(index) + "]";
}

std::string displayPath(const std::string& path) {
    return path.empty() ? "(top level)" : path;
}

} // namespace shadelab::scene::loader
