// SPDX-License-Identifier: MIT
// The shared line rules of the OBJ and MTL readers (see TextLines.h).

#include "geometry/TextLines.h"

#include <algorithm>

namespace shadelab::geometry {

bool isLineSpace(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

std::vector<std::string_view> lineWords(std::string_view line) {
    std::vector<std::string_view> out;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && isLineSpace(line[i])) {
            ++i;
        }
        if (i >= line.size() || line[i] == '#') {
            break;
        }
        const std::size_t start = i;
        while (i < line.size() && !isLineSpace(line[i]) && line[i] != '#') {
            ++i;
        }
        out.push_back(line.substr(start, i - start));
    }
    return out;
}

std::string_view afterFirstWord(std::string_view line) {
    std::size_t start = 0;
    while (start < line.size() && isLineSpace(line[start])) {
        ++start;
    }
    while (start < line.size() && !isLineSpace(line[start]) && line[start] != '#') {
        ++start;
    }
    std::size_t end = std::min(line.find('#', start), line.size());
    while (start < end && isLineSpace(line[start])) {
        ++start;
    }
    while (end > start && isLineSpace(line[end - 1])) {
        --end;
    }
    return line.substr(start, end - start);
}

std::string shownWord(std::string_view word) {
    std::string out;
    for (char c : word.substr(0, 32)) {
        const auto u = static_cast<unsigned char>(c);
        out += u >= 0x20 && u < 0x7F ? c : '?';
    }
    return "'" + out + (word.size() > 32 ? "...'" : "'");
}

bool looksUtf16(std::string_view text) {
    if (text.size() >= 2 &&
        ((text[0] == '\xFF' && text[1] == '\xFE') || (text[0] == '\xFE' && text[1] == '\xFF'))) {
        return true;
    }
    // Without a mark: in the first bytes, every other byte zero and the rest not.
    const std::size_t n = std::min<std::size_t>(text.size(), 64) & ~std::size_t{1};
    bool evenZero = n > 0, oddZero = n > 0, evenSet = n > 0, oddSet = n > 0;
    for (std::size_t i = 0; i < n; i += 2) {
        evenZero = evenZero && text[i] == '\0';
        evenSet = evenSet && text[i] != '\0';
        oddZero = oddZero && text[i + 1] == '\0';
        oddSet = oddSet && text[i + 1] != '\0';
    }
    return (evenZero && oddSet) || (oddZero && evenSet);
}

} // namespace shadelab::geometry
