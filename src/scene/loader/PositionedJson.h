// SPDX-License-Identifier: MIT
#pragma once
// Parsing the scene file's JSON while remembering where every value came from: one SAX pass
// builds the document and, for every JSON path (e.g. "objects[2].material.h"), the byte offset
// where its value and its key start (Positions), so a later message can point at the line and
// column (LineMap). Syntax errors and duplicate keys are found here, with the path being parsed.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "scene/loader/LineMap.h"
#include "scene/loader/Positions.h"

namespace shadelab::scene::loader {

// The format never needs more than a handful of levels; a deeper file is refused while it is
// parsed, so neither the parser's stack nor anything built from it grows with a hostile depth.
inline constexpr std::size_t maxNestingDepth = 64;

// Invalid JSON or a duplicate key: where, at which path, and what is wrong.
struct SyntaxError {
    std::size_t offset;
    std::string path;
    std::string message;
};

struct PositionedJson {
    nlohmann::json document;
    Positions positions;
    std::optional<SyntaxError> error; // when set, document and positions are incomplete
};

PositionedJson parsePositionedJson(std::string_view text);

} // namespace shadelab::scene::loader
