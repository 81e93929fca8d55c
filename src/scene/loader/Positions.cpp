// SPDX-License-Identifier: MIT
// The tree of value positions (see Positions.h).

#include "scene/loader/Positions.h"

#include "scene/loader/JsonPaths.h"

namespace shadelab::scene::loader {

std::string Positions::memberKey(std::size_t parent, std::string_view key) {
    std::string out = std::to_string(parent);
    out += ':';
    out += key;
    return out;
}

std::optional<std::size_t> Positions::member(std::size_t parent, std::string_view key) const {
    const auto it = members_.find(memberKey(parent, key));
    if (it == members_.end()) {
        return std::nullopt;
    }
    return it->second;
}

std::optional<std::size_t> Positions::element(std::size_t parent, std::size_t index) const {
    if (parent >= entries_.size() || entries_[parent].array == 0) {
        return std::nullopt;
    }
    const std::vector<std::uint32_t>& elements = arrays_[entries_[parent].array - 1];
    if (index >= elements.size()) {
        return std::nullopt;
    }
    return elements[index];
}

std::string Positions::path(std::size_t id) const {
    // Walk up to the root, then spell the path from the top down.
    std::vector<std::size_t> chain;
    for (std::size_t at = id; at != root && at < entries_.size(); at = entries_[at].parent) {
        chain.push_back(at);
    }
    std::string out;
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
        const Entry& entry = entries_[*it];
        out = entry.isMember ? memberPath(out, keys_[entry.index]) : elementPath(out, entry.index);
    }
    return out;
}

std::size_t Positions::addRoot(std::size_t valueOffset) {
    entries_.clear();
    keys_.clear();
    arrays_.clear();
    members_.clear();
    const auto at = static_cast<std::uint32_t>(valueOffset);
    entries_.push_back(Entry{root, at, at, 0, 0, false});
    return root;
}

std::size_t Positions::addMember(std::size_t parent, std::string key, std::size_t keyOffset) {
    const auto id = static_cast<std::uint32_t>(entries_.size());
    const auto at = static_cast<std::uint32_t>(keyOffset);
    members_.emplace(memberKey(parent, key), id);
    entries_.push_back(Entry{static_cast<std::uint32_t>(parent), at, at,
                             static_cast<std::uint32_t>(keys_.size()), 0, true});
    keys_.push_back(std::move(key));
    return id;
}

std::size_t Positions::addElement(std::size_t parent, std::size_t valueOffset) {
    const auto id = static_cast<std::uint32_t>(entries_.size());
    if (entries_.at(parent).array == 0) {
        arrays_.emplace_back();
        entries_[parent].array = static_cast<std::uint32_t>(arrays_.size());
    }
    std::vector<std::uint32_t>& elements = arrays_[entries_[parent].array - 1];
    const auto index = static_cast<std::uint32_t>(elements.size());
    elements.push_back(id);
    const auto at = static_cast<std::uint32_t>(valueOffset);
    entries_.push_back(Entry{static_cast<std::uint32_t>(parent), at, at, index, 0, false});
    return id;
}

void Positions::setValueOffset(std::size_t id, std::size_t offset) {
    entries_.at(id).valueOffset = static_cast<std::uint32_t>(offset);
}

} // namespace shadelab::scene::loader
