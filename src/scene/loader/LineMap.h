// SPDX-License-Identifier: MIT
#pragma once
// From a byte offset of a text to its line and column, for messages.

#include <cstddef>
#include <string_view>
#include <utility>
#include <vector>

namespace shadelab::scene::loader {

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
