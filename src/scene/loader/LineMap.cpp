// SPDX-License-Identifier: MIT
// Byte offsets to lines and columns (see LineMap.h).

#include "scene/loader/LineMap.h"

#include <algorithm>

namespace shadelab::scene::loader {

LineMap::LineMap(std::string_view text) : text_(text) {
    lineStarts_.push_back(0);
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i] == '\n') {
            lineStarts_.push_back(i + 1);
        }
    }
}

std::pair<std::size_t, std::size_t> LineMap::lineColumn(std::size_t offset) const {
    offset = std::min(offset, text_.size());
    const auto it = std::upper_bound(lineStarts_.begin(), lineStarts_.end(), offset);
    const std::size_t line = static_cast<std::size_t>(it - lineStarts_.begin());
    const std::size_t start = lineStarts_[line - 1];
    std::size_t column = 1;
    for (std::size_t i = start; i < offset; ++i) {
        if ((static_cast<unsigned char>(text_[i]) & 0xC0) != 0x80) {
            ++column;
        }
    }
    return {line, column};
}
} // namespace shadelab::scene::loader
