// SPDX-License-Identifier: MIT
#pragma once
// Quoting untrusted text in messages. A scene file, an OBJ file or an argument can hold any
// bytes: a 5 MB word, a multi-byte character, an ESC sequence or a newline. A message that
// quotes one must stay a short single line that the terminal shows as written, so every quote
// goes through these functions.

#include <cstddef>
#include <string>
#include <string_view>

namespace shadelab::scene {

// How many bytes of an input word a message quotes before it cuts the rest with "…".
inline constexpr std::size_t quotedWordBytes = 64;

// The longest prefix of `text` of at most `maxBytes` bytes that does not end inside a UTF-8
// character; "…" follows when anything was cut.
std::string truncateUtf8(std::string_view text, std::size_t maxBytes);

// `text` with every control character (and every byte that is not part of valid UTF-8) written
// as an escape: \n, \t, \r, \e, \xNN. What is left can go to a terminal as one line.
std::string escapeControls(std::string_view text);

// truncateUtf8 then escapeControls: how a message shows a word it did not write itself.
std::string printableWord(std::string_view text, std::size_t maxBytes = quotedWordBytes);

} // namespace shadelab::scene
