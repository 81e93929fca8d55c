// SPDX-License-Identifier: MIT
#pragma once
// Where every value of a parsed JSON document starts (see PositionedJson.h, which fills it).

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace shadelab::scene::loader {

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
    // -- building (parsePositionedJson calls these)
    // --------------------------------------------------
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

} // namespace shadelab::scene::loader
