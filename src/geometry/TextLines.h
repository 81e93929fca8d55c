// SPDX-License-Identifier: MIT
#pragma once
// The line and word rules that the OBJ and MTL readers share, as mainstream loaders read them:
// a line ends at LF, CR (old Mac OS) or CRLF (Windows), a UTF-8 byte-order mark is skipped, a
// word ends at whitespace or a `#` comment, and a UTF-16 file is recognised (and refused by the
// caller with a message that says so, not "no triangles").

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace shadelab::geometry {

bool isLineSpace(char c);

// The whitespace-separated words of one line, up to a comment.
std::vector<std::string_view> lineWords(std::string_view line);

// What follows the first word of `line`, up to a comment, without the spaces around it: a
// name may hold spaces ("usemtl Material 1", Blender's "mtllib my model.mtl").
std::string_view afterFirstWord(std::string_view line);

// A word of the file as a message may show it: at most 32 bytes, printable, in quotes.
std::string shownWord(std::string_view word);

// With its byte-order mark, or ASCII with every other byte zero.
bool looksUtf16(std::string_view text);

// Calls `visit(line, number)` for every line of `text` (numbered from 1), after a UTF-8
// byte-order mark.
template <class Visit> void forEachLine(std::string_view text, Visit&& visit) {
    if (text.starts_with("\xEF\xBB\xBF")) {
        text.remove_prefix(3); // a UTF-8 byte-order mark, as some Windows tools write
    }
    std::size_t number = 0;
    std::size_t start = 0;
    while (start < text.size()) {
        const std::size_t newline = text.find_first_of("\r\n", start);
        const std::size_t end = newline == std::string_view::npos ? text.size() : newline;
        const std::string_view line = text.substr(start, end - start);
        start = end + 1;
        if (end < text.size() && text[end] == '\r' && start < text.size() && text[start] == '\n') {
            ++start;
        }
        visit(line, ++number);
    }
}

} // namespace shadelab::geometry
