#pragma once
// Parsing the scene file's JSON while remembering where every value came from: one SAX pass
// builds the document and, for every JSON path (e.g. "objects[2].material.h"), the byte offset
// where its value and its key start, so a later message can point at the line and column.
// Syntax errors and duplicate keys are found here, with the path being parsed.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace shadelab::scene::loader {

// Byte offsets into the text, by JSON path (see JsonPaths.h).
struct Positions {
    std::unordered_map<std::string, std::size_t> value; // where the value at a path starts
    std::unordered_map<std::string, std::size_t> key;   // where its key starts (object members)
};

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

// Maps byte offsets to 1-based line and column. Columns count characters (UTF-8 code points).
// Keeps a view of the text, which must outlive it.
class LineMap {
public:
    explicit LineMap(std::string_view text);

    std::pair<std::size_t, std::size_t> lineColumn(std::size_t offset) const;

private:
    std::string_view text_;
    std::vector<std::size_t> lineStarts_;
};

} // namespace shadelab::scene::loader
