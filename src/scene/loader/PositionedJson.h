#pragma once
// Parsing the scene file's JSON while remembering where every value came from: one SAX pass
// builds the document and, for every JSON path (e.g. "objects[2].material.h"), the byte offset
// where its value and its key start, so a later message can point at the line and column.
// Syntax errors and duplicate keys are found here, with the path being parsed.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace shadelab::scene::loader {

// The format never needs more than a handful of levels; a deeper file is refused while it is
// parsed, so neither the parser's stack nor anything built from it grows with a hostile depth.
inline constexpr std::size_t maxNestingDepth = 64;

// Where every value of the document starts, as a tree that mirrors the document: each entry
// names its parent and its own key or index, never the full path. A full path per value would
// cost memory quadratic in the depth (and in the length of long keys); this costs a constant
// per value plus each key once. Paths are spelled out (JsonPaths.h) only for a message.
class Positions {
public:
    static constexpr std::size_t root = 0;

    // The entry of the member `key` or element `index` of the container `parent`, if recorded.
    std::optional<std::size_t> member(std::size_t parent, std::string_view key) const;
    std::optional<std::size_t> element(std::size_t parent, std::size_t index) const;

    std::size_t valueOffset(std::size_t id) const { return entries_.at(id).valueOffset; }
    // Where the key of a member starts; for anything else, where its value starts.
    std::size_t keyOffset(std::size_t id) const { return entries_.at(id).keyOffset; }
    // The JSON path of an entry, e.g. "objects[2].material.h" ("" for the root).
    std::string path(std::size_t id) const;
    // The entry a path written by JsonPaths.h names; where part of it is not found (a key cut
    // for display), the deepest entry found. Costs one walk down the path.
    std::size_t find(std::string_view path) const;

    // -- building (PositionedJson.cpp) ---------------------------------------------------------
    std::size_t addRoot(std::size_t valueOffset);
    std::size_t addMember(std::size_t parent, std::string key, std::size_t keyOffset);
    std::size_t addElement(std::size_t parent, std::size_t valueOffset);
    void setValueOffset(std::size_t id, std::size_t offset);

private:
    // 32-bit fields keep an entry small: a file of numbers costs a few times its own size here.
    // Offsets fit, since a scene file is at most maxSceneFileBytes (SceneLoader.h).
    struct Entry {
        std::uint32_t parent;
        std::uint32_t valueOffset;
        std::uint32_t keyOffset;
        std::uint32_t index; // an element's index, a member's key in keys_
        std::uint32_t array; // for an array, its element list in arrays_ (+1; 0: none yet)
        bool isMember;
    };
    static std::string memberKey(std::size_t parent, std::string_view key);

    std::vector<Entry> entries_;
    std::vector<std::string> keys_;
    std::vector<std::vector<std::uint32_t>> arrays_;
    std::unordered_map<std::string, std::uint32_t> members_; // by memberKey(parent, key)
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
